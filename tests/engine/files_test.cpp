#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vp/files.hpp>

namespace vp {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("vp_files_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(WriteFileAtomically, CreatesParentsAndLeavesNoTemporary) {
  fs::path dir = scratch("atomic");
  write_file_atomically(dir / "a" / "b.txt", "hello");
  EXPECT_EQ(slurp(dir / "a" / "b.txt"), "hello");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "a"), fs::directory_iterator{}), 1);
  fs::remove_all(dir);
}

TEST(WriteFileAtomically, NamesTheFileWhenItCannotWrite) {
  try {
    write_file_atomically("/proc/vp_cannot_write_here/x.txt", "x");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/vp_cannot_write_here"), std::string::npos) << e.what();
  }
}

TEST(PartialFile, TakesItsNameOnlyOnCommit) {
  fs::path dir = scratch("partial");
  {
    PartialFile f(dir / "r.jsonl");
    f.write_line("one");
    EXPECT_FALSE(fs::exists(dir / "r.jsonl"));
    EXPECT_EQ(slurp(dir / "r.jsonl.partial"), "one\n") << "flushed per line";
    f.commit();
  }
  EXPECT_EQ(slurp(dir / "r.jsonl"), "one\n");
  EXPECT_FALSE(fs::exists(dir / "r.jsonl.partial"));
  {
    PartialFile f(dir / "s.jsonl");
    f.write_line("two");
    f.abandon();
  }
  EXPECT_FALSE(fs::exists(dir / "s.jsonl"));
  EXPECT_EQ(slurp(dir / "s.jsonl.partial"), "two\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vp
