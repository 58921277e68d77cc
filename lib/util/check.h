// Argument checks shared by the core. Each throws pb::Error with a message of the form
// "<name> = <value> is out of range; it must be <rule>" so that every caller sees the argument
// and its allowed range, as the C API rules require (docs/method.md#c-api, rule 3).
#pragma once

#include <cstdint>
#include <string>

namespace pb {

// Shortest text that reads back as the same double ("0.1", "6.072e-03", "nan").
std::string format_number(double value);

// Fails with InvalidArgument when `value` is NaN or infinite.
void require_finite(const char* name, double value);

// Fails unless `value` is finite and > 0.
void require_positive(const char* name, double value, const char* unit);

// Fails unless `value` is finite and >= 0.
void require_non_negative(const char* name, double value, const char* unit);

// Fails unless lo < value < hi (open interval) and finite.
void require_open_interval(const char* name, double value, double lo, double hi);

// Fails unless lo <= value <= hi.
void require_integer_range(const char* name, std::int64_t value, std::int64_t lo, std::int64_t hi);

}  // namespace pb
