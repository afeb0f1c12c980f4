#include "pnm_header.hpp"

#include <climits>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace vp::codecs {

namespace {
bool is_blank(int c) { return c == ' ' || (c >= '\t' && c <= '\r'); }  // isspace in the C locale
bool is_digit(int c) { return c >= '0' && c <= '9'; }
}  // namespace

bool is_pnm(const std::vector<unsigned char>& bytes) {
  return bytes.size() >= 3 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '6' && is_blank(bytes[2]);
}

int PnmReader::next() {
  if (at >= bytes.size()) throw std::runtime_error("PNM: the file ends early");
  return bytes[at++];
}

int read_pnm_number(PnmReader& in, int max_digits) {
  int code = in.next();
  while (!is_digit(code)) {
    if (code == '#') {
      do code = in.next();
      while (code != '\n' && code != '\r');
      code = in.next();
    } else if (is_blank(code)) {
      while (is_blank(code)) code = in.next();
    } else {
      const std::string shown =
          code >= 0x20 && code < 0x7f ? std::string("'") + char(code) + "'" : "byte value " + std::to_string(code);
      throw std::runtime_error("PNM: byte " + std::to_string(in.at - 1) + " is " + shown + ", not a number");
    }
  }
  std::int64_t value = 0;
  int digits = 0;
  do {
    value = value * 10 + (code - '0');
    if (value > INT_MAX)
      throw std::runtime_error("PNM: a number at byte " + std::to_string(in.at - 1) + " is too large");
    if (max_digits != 0 && ++digits >= max_digits) break;
    code = in.next();
  } while (is_digit(code));
  return static_cast<int>(value);
}

PnmHeader read_pnm_header(PnmReader& in) {
  PnmHeader h;
  in.next();  // 'P', as is_pnm checked
  h.kind = in.next() - '0';
  h.width = read_pnm_number(in);
  h.height = read_pnm_number(in);
  h.maxval = h.bitmap() ? 1 : read_pnm_number(in);
  if (h.maxval > 65535)
    throw std::runtime_error("PNM: the maximum value " + std::to_string(h.maxval) + " is over 65535");
  return h;
}

}  // namespace vp::codecs
