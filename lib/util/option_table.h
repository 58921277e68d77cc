// A table of named numeric options: the key/value interface behind pb_rem_options_set(),
// pb_ptm_options_set() and friends. Each field knows its allowed range and the text that
// describes it, so every rejected value produces "<key> = <value> is out of range; it must be
// <rule>" and an unknown key lists the known ones.
#pragma once

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "util/check.h"
#include "util/error.h"

namespace pb {

template <class Options>
struct OptionField {
  double lo = 0, hi = 0;
  bool open_lo = false, open_hi = false;  // exclude the bound itself
  bool integer = false;                   // whole numbers only (integer and bool members)
  std::function<void(Options&, double)> set;
  std::function<double(const Options&)> get;
  std::string rule;  // e.g. "in [0, 1]"
};

// A field bound to a data member; integral (and bool) members accept whole numbers only.
template <class Options, class T>
OptionField<Options> option_field(T Options::*member, double lo, double hi, std::string rule,
                                  bool open_lo = false, bool open_hi = false) {
  OptionField<Options> f;
  f.lo = lo;
  f.hi = hi;
  f.open_lo = open_lo;
  f.open_hi = open_hi;
  f.integer = std::is_integral_v<T>;
  f.set = [member](Options& o, double v) { o.*member = static_cast<T>(v); };
  f.get = [member](const Options& o) { return static_cast<double>(o.*member); };
  f.rule = std::move(rule);
  return f;
}

template <class Options>
class OptionTable {
 public:
  // `kind` names the family in messages, e.g. "REM option".
  OptionTable(std::string kind, std::map<std::string, OptionField<Options>> fields)
      : kind_(std::move(kind)), fields_(std::move(fields)) {}

  void set(Options& options, const std::string& key, double value) const {
    const OptionField<Options>& f = field(key);
    require_finite(key.c_str(), value);
    const bool ok = (f.open_lo ? value > f.lo : value >= f.lo) && (f.open_hi ? value < f.hi : value <= f.hi) &&
                    (!f.integer || value == std::floor(value));
    if (!ok)
      throw Error(ErrorKind::OutOfRange, key + " = " + format_number(value) + " is out of range; it must be " + f.rule);
    f.set(options, value);
  }

  double get(const Options& options, const std::string& key) const { return field(key).get(options); }

  std::vector<std::string> keys() const {
    std::vector<std::string> names;
    for (const auto& entry : fields_) names.push_back(entry.first);
    return names;
  }

 private:
  const OptionField<Options>& field(const std::string& key) const {
    const auto it = fields_.find(key);
    if (it == fields_.end()) {
      std::string known;
      for (const auto& entry : fields_) known += (known.empty() ? "" : ", ") + entry.first;
      throw Error(ErrorKind::InvalidArgument, "key = \"" + key + "\" is not a " + kind_ + "; known: " + known);
    }
    return it->second;
  }

  std::string kind_;
  std::map<std::string, OptionField<Options>> fields_;
};

}  // namespace pb
