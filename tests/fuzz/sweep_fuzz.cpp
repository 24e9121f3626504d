// libFuzzer target: the sweep reader. The input is a sweep file, read from disk as the CLI reads
// it, beside a real base scenario (base_small.yaml, from tests/data/sweeps/); a sweep that
// loads is expanded into its runs (every run's scenario loaded and validated), its sort metric
// checked and every run's command line built.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "iceplan/batch.hpp"

namespace {

// Each run loads the base scenario once: a product of axes beyond this is slow, not wrong.
constexpr std::size_t kMaxRunsExpanded = 64;

const std::filesystem::path& sweep_path() {
  static const std::filesystem::path path = [] {
    const std::filesystem::path dir = iceplan::fuzz::scratch_directory();
    std::ifstream base(std::string(ICEPLAN_SOURCE_DIR) + "/tests/data/sweeps/base_small.yaml");
    std::ostringstream text;
    text << base.rdbuf();
    iceplan::fuzz::write_text(dir / "base_small.yaml", text.str());
    return dir / "fuzz.sweep.yaml";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace iceplan;
  const std::string path = sweep_path().string();
  fuzz::write_text(path, fuzz::text_of(data, size));
  fuzz::expect_only_input_errors([&] {
    if (!is_sweep_file(path)) return;
    const Sweep sweep = load_sweep(path);
    std::size_t runs = 1;
    for (const Axis& axis : sweep.axes) {
      runs *= std::max<std::size_t>(axis.values.size(), 1);
      if (runs > kMaxRunsExpanded) return;
    }
    const std::vector<SweepRun> expanded = expand_sweep(sweep);
    check_sort_metric(sweep, expanded, sweep.sort_metric);
    for (const SweepRun& run : expanded) solve_arguments(sweep, run, "OUT/" + run.name);
  });
  return 0;
}
