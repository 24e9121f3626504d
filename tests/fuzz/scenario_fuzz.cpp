// libFuzzer target: the scenario loader with `--set` overrides. The input is a scenario's YAML,
// optionally followed by a line "#--set" (a YAML comment, so a real scenario is a seed as it
// is) and one override "key.path=value" per line, parsed as the command line's --set.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "iceplan/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace iceplan;
  const std::vector<fuzz::Section> sections =
      fuzz::sections_of(fuzz::text_of(data, size), "#--set");
  std::vector<Override> overrides;
  for (std::size_t s = 1; s < sections.size(); ++s) {
    for (const std::string& line : fuzz::lines_of(sections[s].body)) {
      fuzz::expect_only_input_errors([&] { overrides.push_back(parse_override(line)); });
    }
  }
  fuzz::expect_only_input_errors([&] {
    // The loader validates every value, the mpc: section's against the flight included.
    load_scenario_text(sections.front().body, "fuzz.yaml", overrides);
  });
  return 0;
}
