// libFuzzer target: the .json domain reader (parse + discretize) on arbitrary
// text, then mesh() on what it reads. Only InputError may come out.
#include <cstdint>

#include "fuzz_outcome.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return quadsplit::fuzz::read_then_mesh(data, size, [](std::istream& in, std::vector<std::string>* warnings) {
    return quadsplit::read_json_domain(in, "fuzz.json", {}, warnings);
  });
}
