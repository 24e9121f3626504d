// libFuzzer target: the command line's parse step, with the app main() builds (every
// subcommand, option and check). The input is one argument per line. Commands are not run
// (they solve, fly and write); a parse error is formatted as main() prints it.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "fuzz_support.hpp"

namespace {

// More arguments than any command takes, so that every option can appear with its value.
constexpr std::size_t kMaxArguments = 64;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace iceplan;
  std::vector<std::string> arguments = fuzz::lines_of(fuzz::text_of(data, size));
  if (arguments.size() > kMaxArguments) arguments.resize(kMaxArguments);
  const std::unique_ptr<cli::CommandLine> line = cli::make_command_line();
  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());  // CLI11's order
  try {
    line->app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    std::ostringstream out, err;
    line->app.exit(e, out, err);
  }
  return 0;
}
