#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <thread>
#include <vp/files.hpp>
#include <vp/image_files.hpp>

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

void write_bytes(const fs::path& file, const std::vector<uchar>& bytes, std::size_t count) {
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(count));
}

// Whole files pass; any cut, even of the last byte, is found; other formats are not judged.
TEST(ImageFileHeader, FindsJpegsAndPngsCutShortAndTheirSizeAndPnmsSize) {
  fs::path dir = scratch("truncated");
  fs::create_directories(dir);
  cv::Mat photo(90, 130, CV_8UC3);
  cv::randu(photo, 0, 255);
  for (const std::string ext : {".jpg", ".png"}) {
    for (const bool progressive : {false, true}) {
      if (progressive && ext == ".png") continue;
      std::vector<uchar> bytes;
      cv::imencode(ext, photo, bytes,
                   progressive ? std::vector<int>{cv::IMWRITE_JPEG_PROGRESSIVE, 1} : std::vector<int>{});
      const fs::path file = dir / ("p" + ext);
      write_bytes(file, bytes, bytes.size());
      EXPECT_EQ(inspect_image_file(file.string()).truncated, "") << ext << (progressive ? " progressive" : "");
      EXPECT_EQ(inspect_image_file(file.string()).size, photo.size()) << "from the header";
      for (const double share : {0.03, 0.5, 0.97}) {
        write_bytes(file, bytes, static_cast<std::size_t>(share * static_cast<double>(bytes.size())));
        EXPECT_THAT(inspect_image_file(file.string()).truncated, ::testing::HasSubstr("is truncated"))
            << ext << " " << share;
      }
      write_bytes(file, bytes, bytes.size() - 1);
      EXPECT_THAT(inspect_image_file(file.string()).truncated, ::testing::HasSubstr("p" + ext + "' is truncated"));
    }
  }
  // Bytes where a marker should be: libjpeg skips them (with a warning) and decodes the frame
  // behind, whose size the header check must see too (a bomb could hide behind them).
  std::vector<uchar> bytes;
  cv::imencode(".jpg", photo, bytes);
  ASSERT_EQ(bytes[20], 0xff) << "an APP0 of 16 bytes, then the next marker";
  bytes.insert(bytes.begin() + 20, 40, 0);
  write_bytes(dir / "junk.jpg", bytes, bytes.size());
  EXPECT_EQ(inspect_image_file((dir / "junk.jpg").string()).size, photo.size());
  EXPECT_EQ(inspect_image_file((dir / "junk.jpg").string()).truncated, "");
  // Found by the image fuzzer: an APP0 whose length says 1. libjpeg reads on after the two length
  // bytes, to the frame; the check stopped there and saw no size, so max_pixels let a frame of
  // 64515 x 12552 through (2.4 GB decoded).
  cv::imencode(".jpg", photo, bytes);
  bytes[4] = 0, bytes[5] = 1;
  write_bytes(dir / "short_app0.jpg", bytes, bytes.size());
  EXPECT_EQ(inspect_image_file((dir / "short_app0.jpg").string()).size, photo.size());
  write_bytes(dir / "x.bmp", {'B', 'M', 0, 1}, 4);
  EXPECT_EQ(inspect_image_file((dir / "x.bmp").string()).truncated, "") << "not a format it judges";
  // A PNM's size from its header, comments and all, for max_pixels; a malformed one has none.
  const std::string pgm = "P5\n# a bomb\n40000 # wide\n30000\n255\n";
  write_bytes(dir / "bomb.pgm", {pgm.begin(), pgm.end()}, pgm.size());
  EXPECT_EQ(inspect_image_file((dir / "bomb.pgm").string()).size, cv::Size(40000, 30000));
  write_bytes(dir / "bad.pgm", {'P', '6', ' ', 'x'}, 4);
  EXPECT_EQ(inspect_image_file((dir / "bad.pgm").string()).size, cv::Size());
  fs::remove_all(dir);
}

// What a reader of a FIFO receives until the writer closes it, read on a thread of its own.
class FifoReader {
 public:
  explicit FifoReader(const fs::path& fifo)
      : thread_([this, fifo] {
          std::ifstream in(fifo);
          std::stringstream s;
          s << in.rdbuf();
          got_ = s.str();
        }) {}
  std::string wait() {
    thread_.join();
    return got_;
  }

 private:
  std::string got_;
  std::thread thread_;
};

// A FIFO (or a character device: `--trace /dev/stdout`) at an output path is written into, never
// replaced by a regular file (as root, a sink's path of /dev/null had replaced /dev/null).
TEST(WriteFileAtomically, WritesIntoAFifoInsteadOfReplacingIt) {
  fs::path dir = scratch("fifo");
  fs::create_directories(dir);
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  FifoReader whole(fifo);
  write_file_atomically(fifo, "hello");
  EXPECT_EQ(whole.wait(), "hello");
  EXPECT_TRUE(fs::is_fifo(fifo));
  FifoReader lines(fifo);
  {
    PartialFile f(fifo);
    f.write_line("one");
    f.write_line("two");
    f.commit();
  }
  EXPECT_EQ(lines.wait(), "one\ntwo\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1) << "no .partial, no temporary";
  fs::remove_all(dir);
}

TEST(WriteFileAtomically, RefusesAFolderAtTheOutputPath) {
  fs::path dir = scratch("folder");
  fs::create_directories(dir / "out.txt");
  for (int writer = 0; writer < 2; ++writer) {
    try {
      if (writer == 0) write_file_atomically(dir / "out.txt", "x");
      if (writer == 1) PartialFile f(dir / "out.txt");
      FAIL() << "no error";
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("out.txt': it is a folder")) << e.what();
    }
  }
  EXPECT_TRUE(fs::is_directory(dir / "out.txt"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vp
