#pragma once
// The tests' network, written with Debian's python3-onnx: a 3x3 convolution of C input channels
// into two known filters — channel 0 the first input channel itself, channel 1 the last one's
// horizontal difference (right minus left, zeros beyond the border) plus 0.5.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace vp::test {

inline constexpr const char* kTinyNetworkWriter = R"(import sys
import numpy as np
import onnx
from onnx import helper, TensorProto
c_in = int(sys.argv[2])
w = np.zeros((2, c_in, 3, 3), np.float32)
w[0, 0, 1, 1] = 1.0
w[1, c_in - 1, 1, 0], w[1, c_in - 1, 1, 2] = -1.0, 1.0
b = np.array([0.0, 0.5], np.float32)
node = helper.make_node("Conv", ["image", "w", "b"], ["feature"], pads=[1, 1, 1, 1], kernel_shape=[3, 3])
graph = helper.make_graph([node], "tiny_conv",
    [helper.make_tensor_value_info("image", TensorProto.FLOAT, [1, c_in, None, None])],
    [helper.make_tensor_value_info("feature", TensorProto.FLOAT, [1, 2, None, None])],
    [helper.make_tensor("w", TensorProto.FLOAT, w.shape, w.flatten()),
     helper.make_tensor("b", TensorProto.FLOAT, b.shape, b)])
model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 11)])
onnx.checker.check_model(model)
onnx.save(model, sys.argv[1])
)";

// The first python3 that has onnx: the one on PATH, else Debian's own (a virtualenv's may lack
// it); empty when neither has.
inline std::string python_with_onnx() {
  for (const char* python : {"python3", "/usr/bin/python3"}) {
    if (std::system((std::string(python) + " -c 'import onnx' 2>/dev/null").c_str()) == 0) return python;
  }
  return "";
}

// Writes the network for `input_channels` channels to `file` (the script goes to `scratch`).
inline bool write_tiny_network(const std::string& python, const std::filesystem::path& file, int input_channels,
                               const std::filesystem::path& scratch) {
  const std::filesystem::path script = scratch / "write_tiny_network.py";
  std::ofstream(script) << kTinyNetworkWriter;
  const std::string cmd = python + " " + script.string() + " " + file.string() + " " + std::to_string(input_channels);
  return std::system(cmd.c_str()) == 0;
}

}  // namespace vp::test
