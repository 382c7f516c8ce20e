// Subcommand registry of the `swarmnav` CLI: each subcommand lives in its own file and registers itself
// with a static SWARMNAV_COMMAND(...) object, so adding one touches only its file and CMakeLists.txt.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace swarmnav::cli {

// Adds the subcommand's options to `sub` and returns the action run after parsing. The action returns
// the process exit code; it throws swarmnav::InputError for bad input (exit 2, message on stderr).
using CommandSetup = std::function<std::function<int()>(CLI::App& sub)>;

struct CommandSpec {
  std::string name;
  std::string description;
  CommandSetup setup;
};

std::vector<CommandSpec>& Registry();

// For every --seed, as ->transform (the digits it keeps are what CLI11 converts): decimal digits only,
// at most 2^64 - 1, leading zeros dropped. CLI11 alone reads "-1" into an unsigned seed as 2^64 - 1,
// saturates a larger number to it, and reads "010" as octal 8: each would run silently with another
// seed than the user meant.
inline const CLI::Validator& SeedDigits() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
          return "must be a non-negative integer (decimal digits), got '" + s + "'";
        const size_t first = std::min(s.find_first_not_of('0'), s.size() - 1);  // leading zeros do not count
        const std::string digits = s.substr(first);
        if (digits.size() > 20 || (digits.size() == 20 && digits > "18446744073709551615"))
          return "must be at most 18446744073709551615 (2^64 - 1), got '" + s + "'";
        s = digits;  // decimal, whatever CLI11 makes of a leading 0
        return "";
      },
      "UINT");
  return v;
}

// For every --video: an .mp4 path (the recorder writes H.264 in an MP4 container, whatever the name).
inline const CLI::Validator& Mp4Path() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        if (s.size() < 4 || s.compare(s.size() - 4, 4, ".mp4") != 0)
          return "'" + s + "' must end in .mp4 (the video is H.264 in an MP4 container)";
        return "";
      },
      "FILE.mp4");
  return v;
}

// A number option that must be finite and in [lo, hi] (CLI::Range lets NaN through); `what` names it in
// the message: "must be a finite number of <what> in [lo, hi] (got 'x')".
inline CLI::Validator FiniteIn(double lo, double hi, const std::string& what, const std::string& range) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(s.c_str(), &end);
        if (end == s.c_str() || *end != '\0' || !std::isfinite(x) || x < lo || x > hi)
          return "must be a finite number of " + what + " in " + range + " (got '" + s + "')";
        return "";
      },
      "SECONDS");
}

// For every --seconds (simulated time): a finite number in [0, 1e6] s, the bound of the scenes'
// swarmnav/time_limit; 0 where a command reads it as "each scene's own time limit".
inline const CLI::Validator& SimulatedSeconds() {
  static const CLI::Validator v = FiniteIn(0, 1e6, "simulated seconds", "[0, 1e6]");
  return v;
}

struct Registrar {
  explicit Registrar(CommandSpec spec) { Registry().push_back(std::move(spec)); }
};

}  // namespace swarmnav::cli

#define SWARMNAV_CONCAT_INNER(a, b) a##b
#define SWARMNAV_CONCAT(a, b) SWARMNAV_CONCAT_INNER(a, b)
#define SWARMNAV_COMMAND(name, description, setup) \
  static ::swarmnav::cli::Registrar SWARMNAV_CONCAT(swarmnav_cmd_, __LINE__)({name, description, setup})
