// libFuzzer target: the .json domain reader (parse + discretize) on arbitrary
// text, then mesh() on what it reads. Only InputError may come out.
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_outcome.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 20000) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::istringstream in(text);
  std::vector<std::string> warnings;
  quadsplit::Domain domain;
  try {
    domain = quadsplit::read_json_domain(in, "fuzz.json", {}, &warnings);
  } catch (const quadsplit::InputError&) {
    return 0;
  }
  quadsplit::fuzz::mesh_or_refuse(domain);
  return 0;
}
