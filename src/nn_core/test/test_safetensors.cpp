#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "nn_core/nn_core.hpp"

using nn_core::Shape;
using nn_core::Tensor;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/" + name;
}

/// Writes an 8-byte length, the header text and `data_bytes` zero bytes; `length` overrides the
/// stored header length when given.
void write_raw(const std::string& path, const std::string& header, size_t data_bytes,
               int64_t length = -1) {
  std::ofstream out(path, std::ios::binary);
  const uint64_t n = length >= 0 ? static_cast<uint64_t>(length) : header.size();
  out.write(reinterpret_cast<const char*>(&n), 8);
  out << header;
  out << std::string(data_bytes, '\0');
}

void expect_rejected(const std::string& header, size_t data_bytes, const std::string& message,
                     int64_t length = -1) {
  const std::string path = temp_path("nn_core_corrupt.safetensors");
  write_raw(path, header, data_bytes, length);
  EXPECT_THAT([&] { nn_core::load_safetensors(path); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(message)))
      << header;
  std::remove(path.c_str());
}

const char* kGood = R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})";

}  // namespace

TEST(Safetensors, RoundTripKeepsNamesShapesValuesAndMetadata) {
  nn_core::Generator g(1);
  nn_core::StateDict tensors{{"layer.weight", Tensor::randn(Shape{3, 4}, g)},
                             {"layer.bias", Tensor::randn(Shape{4}, g)},
                             {"scalar", Tensor::scalar(2.5f)},
                             {"empty", Tensor::zeros(Shape{0, 3})}};
  const std::string path = temp_path("nn_core_roundtrip.safetensors");
  nn_core::save_safetensors(path, tensors, {{"format", "pt"}, {"step", "12"}});
  const nn_core::Checkpoint loaded = nn_core::load_safetensors(path);
  ASSERT_EQ(loaded.tensors.size(), tensors.size());
  for (const auto& [name, tensor] : tensors) {
    const Tensor& got = loaded.tensors.at(name);
    EXPECT_EQ(got.shape(), tensor.shape()) << name;
    EXPECT_EQ(got.to_vector(), tensor.to_vector()) << name;
  }
  EXPECT_EQ(loaded.metadata.at("step"), "12");
  EXPECT_EQ(loaded.metadata.at("format"), "pt");
  std::remove(path.c_str());
}

TEST(Safetensors, ModuleStateDictSurvivesAFile) {
  nn_core::Generator g(2);
  auto a = nn_core::make_mlp({5, {8}, 3}, g);
  auto b = nn_core::make_mlp({5, {8}, 3}, g);
  const std::string path = temp_path("nn_core_module.safetensors");
  nn_core::save_safetensors(path, a->state_dict());
  b->load_state_dict(nn_core::load_safetensors(path).tensors);
  const Tensor x = Tensor::randn(Shape{2, 5}, g);
  EXPECT_EQ(a->forward(x).to_vector(), b->forward(x).to_vector());
  std::remove(path.c_str());
}

TEST(Safetensors, HeaderIsPaddedToEightBytesAndNoTemporaryFileRemains) {
  const std::string path = temp_path("nn_core_padding.safetensors");
  nn_core::save_safetensors(path, {{"x", Tensor::ones(Shape{3})}});
  std::ifstream in(path, std::ios::binary);
  uint64_t length = 0;
  in.read(reinterpret_cast<char*>(&length), 8);
  EXPECT_EQ(length % 8, 0u);
  std::ifstream temporary(path + ".tmp");
  EXPECT_FALSE(temporary.good());
  std::remove(path.c_str());
}

TEST(Safetensors, SaveRejectsReservedNamesAndUnwritablePaths) {
  EXPECT_THROW(nn_core::save_safetensors(temp_path("x.safetensors"),
                                         {{"__metadata__", Tensor::ones(Shape{1})}}),
               std::invalid_argument);
  EXPECT_THROW(
      nn_core::save_safetensors("/nonexistent_dir/x.safetensors", {{"x", Tensor::ones(Shape{1})}}),
      std::runtime_error);
}

TEST(Safetensors, EachKindOfCorruptFileIsRejectedWithItsOwnMessage) {
  const std::string good = temp_path("nn_core_good.safetensors");
  write_raw(good, kGood, 8);
  EXPECT_EQ(nn_core::load_safetensors(good).tensors.at("a").shape(), (Shape{2}));
  std::remove(good.c_str());
  const std::string path = temp_path("nn_core_short.safetensors");
  std::ofstream(path, std::ios::binary) << "abc";
  EXPECT_THAT([&] { nn_core::load_safetensors(path); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("shorter than the 8-byte header")));
  std::remove(path.c_str());
  EXPECT_THAT([] { nn_core::load_safetensors(temp_path("does_not_exist.safetensors")); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("cannot open file")));
  expect_rejected(kGood, 8, "exceeds the", 4000);
  expect_rejected(kGood, 8, "exceeds the limit", int64_t{200'000'000});
  expect_rejected("{\"a\": ", 0, "not valid JSON");
  expect_rejected("[1, 2]", 0, "must be a JSON object");
  expect_rejected(R"({"a":{"dtype":"F16","shape":[2],"data_offsets":[0,4]}})", 4,
                  "dtype must be \"F32\", got \"F16\"");
  expect_rejected(R"({"a":{"dtype":"F32","shape":[2]}})", 8, "missing field 'data_offsets'");
  expect_rejected(R"({"a":{"dtype":"F32","shape":[-2],"data_offsets":[0,8]}})", 8,
                  "shape entry must be a non-negative integer");
  expect_rejected(R"({"a":{"dtype":"F32","shape":[1,1,1,1,1],"data_offsets":[0,4]}})", 4,
                  "at most 4 sizes");
  expect_rejected(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,12]}})", 12,
                  "span 12 bytes");
  expect_rejected(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[8,0]}})", 8,
                  "begin 8 > end 0");
  expect_rejected(kGood, 4, "beyond the 4-byte data buffer");
  expect_rejected(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},)"
                  R"("b":{"dtype":"F32","shape":[2],"data_offsets":[4,12]}})",
                  12, "'a' and 'b' overlap");
  expect_rejected(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[4,12]}})", 12,
                  "bytes [0, 4) belong to no tensor");
  expect_rejected(kGood, 12, "data buffer has 12 bytes but the tensors cover 8");
  expect_rejected(R"({"__metadata__":{"k":3}})", 0, "__metadata__ 'k' must be a string");
}

TEST(Safetensors, PlainNumpyReadsWhatNnCoreWrites) {
  if (std::system(NN_CORE_TEST_PYTHON " -c 'import numpy' > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "python3 with numpy not available at " NN_CORE_TEST_PYTHON
                    "; interoperability not checked";
  }
  const std::string path = temp_path("nn_core_numpy.safetensors");
  const Tensor w = Tensor::from_vector(Shape{2, 3}, {1.5f, -2.0f, 3.25f, 0.0f, 1e-3f, -7.0f});
  nn_core::save_safetensors(path, {{"w", w}, {"b", Tensor::from_vector(Shape{2}, {4.0f, 5.0f})}},
                            {{"origin", "nn_core"}});
  const std::string script = temp_path("nn_core_read.py");
  std::ofstream(script)
      << "import json, struct, sys\n"
         "import numpy as np\n"
         "raw = open(sys.argv[1], 'rb').read()\n"
         "n = struct.unpack('<Q', raw[:8])[0]\n"
         "header = json.loads(raw[8:8 + n])\n"
         "data = raw[8 + n:]\n"
         "def get(name):\n"
         "    e = header[name]\n"
         "    assert e['dtype'] == 'F32'\n"
         "    b, end = e['data_offsets']\n"
         "    return np.frombuffer(data[b:end], dtype='<f4').reshape(e['shape'])\n"
         "w, b = get('w'), get('b')\n"
         "assert w.shape == (2, 3) and b.shape == (2,)\n"
         "assert header['__metadata__']['origin'] == 'nn_core'\n"
         "print('%.6f %.6f %.6f' % (w.sum(), w[1, 2], (w @ np.ones(3)).dot(b)))\n";
  const std::string out_path = temp_path("nn_core_read.txt");
  ASSERT_EQ(
      std::system(
          (std::string(NN_CORE_TEST_PYTHON " ") + script + " " + path + " > " + out_path).c_str()),
      0);
  std::ifstream result(out_path);
  double total, last, dot;
  result >> total >> last >> dot;
  EXPECT_NEAR(total, -4.249, 1e-5);
  EXPECT_NEAR(last, -7.0, 1e-6);
  EXPECT_NEAR(dot, 2.75 * 4.0 + (-6.999) * 5.0, 1e-4);
  for (const std::string& p : {path, script, out_path}) std::remove(p.c_str());
}
