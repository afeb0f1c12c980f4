#pragma once
// PBM, PGM and PPM files (P1 to P6) decoded here rather than by cv::imread, so that a folder of edge
// maps is read without loading OpenCV's imgcodecs and the 120 libraries it links (0.1 s, paid
// before the first item of every run). The pixels are imread's, quirks included: OpenCV 4.6's
// PxMDecoder scales ASCII samples to 255 but copies binary ones as stored, keeps 16-bit samples
// as stored (no scaling to 65535) and shifts them right by 8 for an 8-bit result.
#include <string>
#include <vector>

#include "imread_rules.hpp"
#include "pnm_header.hpp"

namespace vp::codecs {

// Decodes a PNM as cv::imread(path, flags) would (flags IMREAD_COLOR, IMREAD_GRAYSCALE or
// IMREAD_UNCHANGED), within OpenCV's size limits. Returns an empty matrix with the reason in
// `error` when the header or the data is malformed or ends early, and an empty matrix with no
// error when imread decodes nothing without saying why (a zero width, height or maximum).
cv::Mat decode_pnm(const std::vector<unsigned char>& bytes, int flags, std::string& error);

}  // namespace vp::codecs
