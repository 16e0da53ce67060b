// libFuzzer target: the .poly reader on arbitrary text, then mesh() on what it reads.
// Only InputError may come out (see fuzz_outcome.hpp).
#include <cstdint>

#include "fuzz_outcome.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return quadsplit::fuzz::read_then_mesh(data, size, [](std::istream& in, std::vector<std::string>* warnings) {
    return quadsplit::read_poly(in, "fuzz.poly", {}, warnings);
  });
}
