// Strict numbers on the command line (see number_checks.h).
#include "number_checks.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace skinsim::apps {
namespace {

enum class Kind { kReal, kSigned, kUnsigned };

// Empty if `text` is a finite real; otherwise the reason.
std::string check_real(const std::string& text) {
  if (text.empty()) return "expected a number, got nothing";
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return "expected a number, got '" + text + "'";
  if (!std::isfinite(v)) return "expected a finite number, got '" + text + "'";
  return "";
}

// Empty if `text` is a decimal integer of the kind's 64-bit range (rewritten without a '+'
// sign or leading zeros, so CLI11 reads it as decimal); otherwise the reason.
std::string check_integer(std::string& text, Kind kind) {
  std::string digits = text;
  bool negative = false;
  if (!digits.empty() && (digits[0] == '+' || digits[0] == '-')) {
    negative = digits[0] == '-';
    digits.erase(0, 1);
  }
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
    return "expected a decimal integer, got '" + text + "'";
  if (negative && kind == Kind::kUnsigned) return "expected an integer >= 0, got '" + text + "'";
  const std::string signed_digits = (negative ? "-" : "") + digits;
  const char* first = signed_digits.data();
  const char* last = first + signed_digits.size();
  if (kind == Kind::kUnsigned) {
    std::uint64_t v = 0;
    const auto r = std::from_chars(first, last, v);
    if (r.ec != std::errc() || r.ptr != last)
      return "integer out of range (at most 18446744073709551615): '" + text + "'";
    text = std::to_string(v);
  } else {
    std::int64_t v = 0;
    const auto r = std::from_chars(first, last, v);
    if (r.ec != std::errc() || r.ptr != last)
      return "integer out of range (-2^63 .. 2^63 - 1): '" + text + "'";
    text = std::to_string(v);
  }
  return "";
}

// The kind of an option from CLI11's type name ("FLOAT", "INT", "UINT", then validators).
bool option_kind(const CLI::Option& opt, Kind& kind) {
  const std::string t = opt.get_type_name();
  auto starts = [&](const char* p) {
    const std::string s(p);
    return t.compare(0, s.size(), s) == 0 && (t.size() == s.size() || t[s.size()] == ':');
  };
  if (starts("FLOAT"))
    kind = Kind::kReal;
  else if (starts("INT"))
    kind = Kind::kSigned;
  else if (starts("UINT"))
    kind = Kind::kUnsigned;
  else
    return false;
  return true;
}

// A check that the (already finite) number satisfies `ok`, else "must be WHAT".
CLI::Validator number_check(bool (*ok)(double), std::string what) {
  return CLI::Validator(
      [ok, what](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end != text.c_str() + text.size() || !ok(v))
          return "must be " + what + ", got '" + text + "'";
        return "";
      },
      "", what);
}
}  // namespace

CLI::Validator positive_number() {
  return number_check([](double v) { return v > 0; }, "> 0");
}

CLI::Validator non_negative_number() {
  return number_check([](double v) { return v >= 0; }, ">= 0");
}

void add_number_checks(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    Kind kind{};
    if (opt->get_expected_min() == 0 || !option_kind(*opt, kind)) continue;
    // transform() runs before the option's own checks (ranges see the checked text).
    opt->transform(CLI::Validator(
        [kind](std::string& text) {
          return kind == Kind::kReal ? check_real(text) : check_integer(text, kind);
        },
        "", "strict number"));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) add_number_checks(*sub);
}

}  // namespace skinsim::apps
