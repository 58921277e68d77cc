#include "phi_model/phi_model_json.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/stat.h>

#include "fit/models.h"
#include "phi_model/quantities.h"
#include "util/atomic_file.h"
#include "util/check.h"
#include "util/error.h"

namespace pb::phi {
namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

constexpr const char* kFormat = "porebed-phi-model";
// Where each text field lives in the file: top level, "source" or "setup".
struct TextKey {
  Text field;
  const char* group;  // "" for the top level
  const char* key;
};
constexpr TextKey kTextKeys[] = {
    {Text::Name, "", "name"},
    {Text::Description, "", "description"},
    {Text::Producer, "", "producer"},
    {Text::Source, "source", "description"},
    {Text::SourceSha256, "source", "sha256"},
    {Text::Set, "setup", "set"},
    {Text::Container, "setup", "container"},
    {Text::PtmVariant, "setup", "ptm_variant"},
    {Text::PoreWalls, "setup", "pore_walls"},
};
constexpr const char* kSetupKeys[kSetupCount] = {"d_mean", "porosity", "n_particles", "n_fractions",
                                                 "expansion_factor", "seeds", "beds"};

// Parse errors name the text and the key path, e.g. "model.json: quantities.K.params[1]: ...".
class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw Error(ErrorKind::Parse, origin_ + ": " + (path.empty() ? "" : path + ": ") + problem);
  }

  const Json& member(const Json& object, const std::string& path, const char* key) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(path, std::string("the key \"") + key + "\" is missing");
    return *it;
  }

  const Json& object(const Json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, "must be a JSON object, not " + std::string(j.type_name()));
    return j;
  }

  double number(const Json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "must be a number, not " + describe(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "must be a finite number");
    return v;
  }

  long long integer(const Json& j, const std::string& path, long long lo, long long hi) const {
    if (!j.is_number_integer() && !(j.is_number_float() && std::floor(j.get<double>()) == j.get<double>()))
      fail(path, "must be a whole number, not " + describe(j));
    const double v = j.get<double>();
    if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)))
      fail(path, format_number(v) + " is out of range; it must be " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<long long>(v);
  }

  std::string text(const Json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "must be a string, not " + describe(j));
    return j.get<std::string>();
  }

  std::vector<double> numbers(const Json& j, const std::string& path, std::size_t n) const {
    if (!j.is_array() || j.size() != n)
      fail(path, "must be an array of " + std::to_string(n) + " numbers, not " + describe(j));
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(number(j[i], path + "[" + std::to_string(i) + "]"));
    return out;
  }

  // null -> empty; otherwise k rows of k numbers, symmetric positive definite.
  std::vector<double> covariance(const Json& j, const std::string& path, int k) const {
    if (j.is_null()) return {};
    const auto n = static_cast<std::size_t>(k);
    if (!j.is_array() || j.size() != n)
      fail(path, "must be null or an array of " + std::to_string(k) + " rows, not " + describe(j));
    std::vector<double> c;
    for (std::size_t i = 0; i < n; ++i)
      for (double v : numbers(j[i], path + "[" + std::to_string(i) + "]", n)) c.push_back(v);
    try {
      require_covariance(c, k, ErrorKind::Parse, "the covariance");
    } catch (const Error& e) {
      fail(path, e.what());
    }
    return c;
  }

  static std::string describe(const Json& j) {
    if (j.is_string()) {
      std::string s = j.get<std::string>().substr(0, 40);
      for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20) c = '?';
      return "\"" + s + "\"";
    }
    return j.type_name();
  }

 private:
  std::string origin_;
};

int model_number(const Reader& r, const Json& j, const std::string& path) {
  const std::string name = r.text(j, path);
  if (name.size() == 2 && name[0] == 'M' && name[1] >= '1' && name[1] <= '6') return name[1] - '0';
  r.fail(path, Reader::describe(j) + " is not a model name; it must be one of M1..M6 (Table 2)");
}

bool close_to(double a, double b, double tolerance) {
  return std::fabs(a - b) <= tolerance * (std::fabs(a) + std::fabs(b)) || (a == 0 && b == 0);
}

Function read_function(const Reader& r, const Json& q, const std::string& path, const QuantityInfo& info) {
  r.object(q, path);
  const int model = model_number(r, r.member(q, path, "model"), path + ".model");
  const int k = fit::param_count(model);
  const long long power = r.integer(r.member(q, path, "length_power"), path + ".length_power", -9, 9);
  if (power != info.length_power)
    r.fail(path + ".length_power", std::to_string(power) + " does not match " + info.key + ", whose unit is " +
                                       info.unit + " (length power " + std::to_string(info.length_power) + ")");
  if (q.contains("unit") && r.text(q["unit"], path + ".unit") != info.unit)
    r.fail(path + ".unit", Reader::describe(q["unit"]) + " does not match " + info.key + "'s unit " + info.unit);
  const std::vector<double> params = r.numbers(r.member(q, path, "params"), path + ".params", static_cast<std::size_t>(k));
  const std::vector<double> covariance =
      q.contains("covariance") ? r.covariance(q["covariance"], path + ".covariance", k) : std::vector<double>{};
  const std::vector<double> range = r.numbers(r.member(q, path, "range"), path + ".range", 2);
  if (!(range[0] <= range[1])) r.fail(path + ".range", "[" + format_number(range[0]) + ", " + format_number(range[1]) + "] is empty");
  if (fit::needs_positive_x(model) && !(range[0] > 0))
    r.fail(path + ".range", "must lie in x > 0 for M" + std::to_string(model));
  const long long points = q.contains("points") ? r.integer(q["points"], path + ".points", 0, 1000000000000LL) : 0;

  Function f;
  if (q.contains("internal")) {
    const std::string ip = path + ".internal";
    const Json& in = r.object(q["internal"], ip);
    f.model = model;
    f.scales.x = r.number(r.member(in, ip, "x_scale"), ip + ".x_scale");
    f.scales.y = r.number(r.member(in, ip, "y_scale"), ip + ".y_scale");
    if (!(f.scales.x > 0) || !(f.scales.y > 0)) r.fail(ip, "x_scale and y_scale must be > 0");
    f.t = r.numbers(r.member(in, ip, "t"), ip + ".t", static_cast<std::size_t>(k));
    f.covariance = in.contains("covariance") ? r.covariance(in["covariance"], ip + ".covariance", k) : std::vector<double>{};
    f.x_min = range[0];
    f.x_max = range[1];
    f.n_points = points;
    // The two forms must describe the same function: a file edited in one place only is refused.
    const std::vector<double> printed = printed_params(f);
    for (int i = 0; i < k; ++i)
      if (!close_to(printed[static_cast<std::size_t>(i)], params[static_cast<std::size_t>(i)], 1e-9))
        r.fail(path + ".params[" + std::to_string(i) + "]",
               format_number(params[static_cast<std::size_t>(i)]) + " disagrees with the internal form, which gives " +
                   format_number(printed[static_cast<std::size_t>(i)]));
    if (covariance.empty() != f.covariance.empty())
      r.fail(path, "a covariance is given in only one of the printed and the internal form");
    const std::vector<double> printed_c = printed_covariance(f);
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k && !covariance.empty(); ++j) {
        const auto a = static_cast<std::size_t>(i * k + j);
        const double scale = std::sqrt(covariance[static_cast<std::size_t>(i * k + i)] *
                                       covariance[static_cast<std::size_t>(j * k + j)]);
        if (!(std::fabs(printed_c[a] - covariance[a]) <= 1e-6 * scale))
          r.fail(path + ".covariance[" + std::to_string(i) + "][" + std::to_string(j) + "]",
                 format_number(covariance[a]) + " disagrees with the internal form, which gives " +
                     format_number(printed_c[a]));
      }
  } else {
    try {  // printed parameters in the model's own variables: unit scales
      f = function_from_printed(model, params, covariance, 1, 1, 0, range[0], range[1], points);
    } catch (const Error& e) {
      r.fail(path, e.what());
    }
  }
  if (q.contains("whiteness")) f.whiteness = r.text(q["whiteness"], path + ".whiteness");
  return f;
}

PhiModel read_model(const Reader& r, const Json& j, const std::string& origin, std::vector<std::string>& skipped) {
  r.object(j, "");
  const Json& format = r.member(j, "", "format");
  if (!format.is_string() || format.get<std::string>() != kFormat)
    r.fail("format", Reader::describe(format) + " is not \"" + kFormat + "\": this is not a porebed Phi model file");
  const long long version = r.integer(r.member(j, "", "format_version"), "format_version", 1, 1000000);
  if (version > kFormatVersion)
    throw Error(ErrorKind::Unsupported, origin + ": format_version " + std::to_string(version) +
                                            " is newer than this porebed reads (" + std::to_string(kFormatVersion) +
                                            "); use a newer porebed");
  const Json& setup = r.object(r.member(j, "", "setup"), "setup");
  const double d_mean = r.number(r.member(setup, "setup", "d_mean"), "setup.d_mean");
  if (!(d_mean > 0)) r.fail("setup.d_mean", format_number(d_mean) + " is out of range; it must be > 0 (metres)");
  PhiModel m(d_mean);
  m.format_version = static_cast<int>(version);
  for (int i = 1; i < kSetupCount; ++i) {
    const auto it = setup.find(kSetupKeys[i]);
    if (it == setup.end() || it->is_null()) continue;
    const std::string path = std::string("setup.") + kSetupKeys[i];
    const double value = r.number(*it, path);
    try {
      set_setup(m, static_cast<SetupValue>(i), value);
    } catch (const Error& e) {
      r.fail(path, e.what());
    }
  }
  for (const TextKey& t : kTextKeys) {
    const Json* group = &j;
    std::string path = t.key;
    if (*t.group != '\0') {
      const auto g = j.find(t.group);
      if (g == j.end()) continue;
      group = &r.object(*g, t.group);
      path = std::string(t.group) + "." + t.key;
    }
    const auto it = group->find(t.key);
    if (it == group->end() || it->is_null()) continue;
    const std::string value = r.text(*it, path);
    try {
      set_text(m, t.field, value);
    } catch (const Error& e) {
      r.fail(path, e.what());
    }
  }
  const Json& quantities_json = r.object(r.member(j, "", "quantities"), "quantities");
  for (auto it = quantities_json.begin(); it != quantities_json.end(); ++it) {
    const int q = find_quantity(it.key());
    if (q < 0) {
      skipped.push_back(it.key());
      continue;
    }
    m.functions[static_cast<std::size_t>(q)] =
        read_function(r, it.value(), "quantities." + it.key(), quantities()[static_cast<std::size_t>(q)]);
  }
  if (m.quantity_count() == 0) r.fail("quantities", "holds no quantity this porebed knows");
  m.text[static_cast<std::size_t>(Text::Origin)] = origin;
  return m;
}

OrderedJson matrix_json(const std::vector<double>& c, int k) {
  if (c.empty()) return nullptr;
  OrderedJson rows = OrderedJson::array();
  for (int i = 0; i < k; ++i) {
    OrderedJson row = OrderedJson::array();
    for (int j = 0; j < k; ++j) row.push_back(c[static_cast<std::size_t>(i * k + j)]);
    rows.push_back(row);
  }
  return rows;
}

OrderedJson finite_array(const std::vector<double>& v, const std::string& what) {
  OrderedJson a = OrderedJson::array();
  for (double x : v) {
    if (!std::isfinite(x))
      throw Error(ErrorKind::NumericalFailure, what + " holds " + format_number(x) +
                                                   ", which a JSON file cannot (its printed form overflows a double)");
    a.push_back(x);
  }
  return a;
}

}  // namespace

std::string model_to_json(const PhiModel& m) {
  if (m.quantity_count() == 0)
    throw Error(ErrorKind::OutOfRange, "the model holds no function; add one with pb_phi_model_add_fit() or "
                                       "pb_phi_model_add_function() before writing it");
  OrderedJson j;
  j["format"] = kFormat;
  j["format_version"] = kFormatVersion;
  j["name"] = m.get(Text::Name);
  j["description"] = m.get(Text::Description);
  j["producer"] = m.get(Text::Producer);
  j["source"] = {{"description", m.get(Text::Source)}, {"sha256", m.get(Text::SourceSha256)}};
  j["variable"] = "x = sigma/d_mean; a quantity of unit length^p is stored as y = Q/d_mean^p";
  OrderedJson setup;
  for (int i = 0; i < kSetupCount; ++i) {
    const double v = m.setup[static_cast<std::size_t>(i)];
    setup[kSetupKeys[i]] = std::isfinite(v) ? OrderedJson(v) : OrderedJson();
  }
  for (const TextKey& t : kTextKeys)
    if (std::string(t.group) == "setup") setup[t.key] = m.get(t.field);
  j["setup"] = setup;
  OrderedJson quantities_json = OrderedJson::object();
  for (std::size_t q = 0; q < m.functions.size(); ++q) {
    if (!m.functions[q]) continue;
    const Function& f = *m.functions[q];
    const QuantityInfo& info = quantities()[q];
    const int k = fit::param_count(f.model);
    const std::string what = std::string("the ") + info.key + " function's parameters";
    OrderedJson e;
    e["unit"] = info.unit;
    e["length_power"] = info.length_power;
    e["model"] = "M" + std::to_string(f.model);
    e["formula"] = fit::formula(f.model);
    e["params"] = finite_array(printed_params(f), what);
    const std::vector<double> c = printed_covariance(f);
    finite_array(c, std::string("the ") + info.key + " function's covariance");
    e["covariance"] = matrix_json(c, k);
    e["range"] = {f.x_min, f.x_max};
    e["points"] = f.n_points;
    e["whiteness"] = f.whiteness;
    e["internal"] = {{"x_scale", f.scales.x}, {"y_scale", f.scales.y}, {"t", finite_array(f.t, what)},
                     {"covariance", matrix_json(f.covariance, k)}};
    quantities_json[info.key] = e;
  }
  j["quantities"] = quantities_json;
  return j.dump(1) + "\n";
}

PhiModel model_from_json(std::string_view text, const std::string& origin, std::vector<std::string>& skipped) {
  const Reader r(origin);
  Json j;
  try {
    j = Json::parse(text.begin(), text.end());
  } catch (const Json::exception& e) {
    // nlohmann's message names the byte where the text stopped being JSON (or was cut short).
    r.fail("", std::string("not valid JSON: ") + e.what());
  }
  return read_model(r, j, origin, skipped);
}

PhiModel read_model_file(const std::string& path, std::vector<std::string>& skipped) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw Error(ErrorKind::Io, "cannot open '" + path + "': " + std::strerror(errno));
  struct stat info {};
  if (::fstat(fileno(file), &info) == 0 && S_ISDIR(info.st_mode)) {
    std::fclose(file);
    throw Error(ErrorKind::Io, "cannot read '" + path + "': it is a folder");
  }
  std::string text;
  char buffer[65536];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
    text.append(buffer, got);
    if (text.size() > kMaxModelFileBytes) {
      std::fclose(file);
      throw Error(ErrorKind::ResourceLimit, "'" + path + "' is larger than 64 MiB; a Phi model file is a few kB");
    }
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) throw Error(ErrorKind::Io, "cannot read '" + path + "'");
  return model_from_json(text, path, skipped);
}

void write_model_file(const PhiModel& m, const std::string& path) {
  const std::string text = model_to_json(m);
  write_file_atomically(path, [&](std::FILE* f) { std::fwrite(text.data(), 1, text.size(), f); });
}

}  // namespace pb::phi
