#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "distill_pipeline/sha256.hpp"

namespace {

// FIPS 180-4 / NIST CSRC example vectors.
TEST(Sha256, MatchesTheNistExampleVectors) {
  EXPECT_EQ(distill_pipeline::sha256_hex(""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(distill_pipeline::sha256_hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(
      distill_pipeline::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
      "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(distill_pipeline::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, HashesAFileLikeItsContents) {
  const auto path =
      std::filesystem::temp_directory_path() / ("sha256_test_" + std::to_string(::getpid()));
  const std::string contents(200000, 'x');
  std::ofstream(path, std::ios::binary) << contents;
  EXPECT_EQ(distill_pipeline::sha256_file_hex(path), distill_pipeline::sha256_hex(contents));
  std::filesystem::remove(path);
  EXPECT_THROW(distill_pipeline::sha256_file_hex(path), std::runtime_error);
}

}  // namespace
