// SHA-256 of a file, in hex (OpenSSL's libcrypto): the Phi model file records the hash of the
// study description it was made from, so that a model can be matched with its study.
#pragma once

#include <string>

namespace pb::cli {

// 64 lowercase hexadecimal digits; throws std::runtime_error when the file cannot be read.
std::string sha256_of_file(const std::string& path);

}  // namespace pb::cli
