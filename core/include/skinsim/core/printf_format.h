// printf-style formatting into a std::string, for report texts that print numbers with
// printf's precision rules (the verdict's and the campaign's cause texts).
#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>

namespace skinsim {

// The text of `f` with its arguments; texts longer than 1023 characters are cut.
inline std::string printf_format(const char* f, ...) __attribute__((format(printf, 1, 2)));
inline std::string printf_format(const char* f, ...) {
  char buf[1024];
  va_list args;
  va_start(args, f);
  std::vsnprintf(buf, sizeof buf, f, args);
  va_end(args);
  return buf;
}

}  // namespace skinsim
