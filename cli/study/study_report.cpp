// report.html of a study (docs/study.md): the paper's section 3 redrawn from the run's files.
//
// Figures (ids in brackets) follow the paper's numbering: PSD requested vs realised (Fig. 4,
// fig-psd), mean diameter (Fig. 6, fig-dmean), porosity (Figs. 7, 9), l_c (Fig. 8), V_s, V_p, V
// (Figs. 10-12), S_p (Fig. 13), S0 Kozeny and Carman (Figs. 14, 15), tau maps (Figs. 16, 18),
// tau (Fig. 17) and tau_core, tau(phi) correlations (Fig. 19). Tables: this run's fitted functions
// next to Eqs. 11-20 and Table 3, Table 4 (indirect vs direct), Table 5 (sensitivity), the
// porosity errors of section 3.4, the closures and the AIC of every model.
#include "study/study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "porebed/porebed.h"
#include "study/paper_values.h"
#include "study/report_closure_check.h"
#include "study/report_tau_verdict.h"
#include "study/study_config.h"
#include "study/svg_plot.h"
#include "util/atomic_file.h"

namespace pb::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using svg::escape;
using svg::num_markup;
using svg::rich_html;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::string kMinus = "\u2212";

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("study report: " + what); }

// ------------------------------------------------------------------------------------------
// Reading the inputs
// ------------------------------------------------------------------------------------------

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path + ": cannot open for reading (missing?)");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) fail(path + ": read error");
  return s.str();
}

json read_json(const std::string& path) {
  const std::string text = read_file(path);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    fail(path + ": not valid JSON: " + e.what());
  }
}

double jnum(const json& v, const std::string& where) {
  if (v.is_null()) return kNaN;
  if (v.is_number()) return v.get<double>();
  fail(where + ": expected a number, found " + std::string(v.type_name()));
}

std::vector<double> jnums(const json& v, const std::string& where) {
  if (!v.is_array()) fail(where + ": expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(jnum(v[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

double jnum_at(const json& obj, const char* key) {
  if (!obj.is_object() || !obj.contains(key)) return kNaN;
  const json& v = obj.at(key);
  return v.is_number() ? v.get<double>() : kNaN;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// A CSV file with a header and text or numeric cells (results.csv has text columns id, set).
struct TextTable {
  std::string path;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;

  int find(const std::string& name) const {
    for (std::size_t j = 0; j < columns.size(); ++j)
      if (columns[j] == name) return static_cast<int>(j);
    return -1;
  }
  int require(const std::string& name) const {
    const int j = find(name);
    if (j < 0) {
      std::string known;
      for (const auto& c : columns) known += (known.empty() ? "" : ", ") + c;
      fail(path + ": no column '" + name + "' (columns: " + known + ")");
    }
    return j;
  }
  const std::string& text(std::size_t row, int col) const { return rows[row][static_cast<std::size_t>(col)]; }
  double number(std::size_t row, int col) const {
    if (col < 0) return kNaN;
    const std::string t = trim(text(row, col));
    if (t.empty() || t == "nan" || t == "NaN" || t == "-nan" || t == "null" || t == "NA") return kNaN;
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0')
      fail(path + ":" + std::to_string(lines[row]) + ": column '" + columns[static_cast<std::size_t>(col)] + "': '" +
           t + "' is not a number");
    return v;
  }
  double number(std::size_t row, const std::string& name) const { return number(row, find(name)); }
};

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  out.push_back(trim(cell));
  return out;
}

TextTable read_table(const std::string& path, const std::vector<std::string>& required) {
  std::ifstream in(path);
  if (!in) fail(path + ": cannot open for reading (missing?)");
  TextTable t;
  t.path = path;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    std::vector<std::string> cells = split_csv(s);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      fail(path + ":" + std::to_string(lineno) + ": " + std::to_string(cells.size()) + " fields, the header has " +
           std::to_string(t.columns.size()));
    t.rows.push_back(std::move(cells));
    t.lines.push_back(lineno);
  }
  if (t.columns.empty()) fail(path + ": empty file (no header line)");
  for (const std::string& c : required) t.require(c);
  return t;
}

// The resolved description (study.json).
struct StudyInfo {
  std::string name;
  double d_mean = kNaN;  // [m]
  double porosity = kNaN;
  long long n_particles = 0;
  int n_fractions = 0;
  std::vector<double> sigmas_mm, ks;
  std::vector<long long> seeds;
  int ptm_nx = 0, ptm_ny = 0;
  std::string ptm_variant;
  long long samples = 0;
  double sigma_base_mm = paper::kSigmaBaseMm;
  std::vector<double> sensitivity_mm;
  double mu = kNaN, rho = kNaN, velocity = kNaN;
  bool permeability = true;
  std::vector<BedSpec> beds;  // the beds the description asks for, in study order
};

// study.json is the runner's own resolved description: read it with the runner's parser.
StudyInfo read_study(const std::string& path) {
  StudyConfig c;
  try {
    c = study_from_json(read_json(path), preset("quick"));
  } catch (const std::invalid_argument& e) {
    fail(path + ": " + e.what());
  }
  StudyInfo s;
  s.name = c.name;
  s.d_mean = c.d_mean;
  s.porosity = c.porosity;
  s.n_particles = c.n_particles;
  s.n_fractions = c.n_fractions;
  for (double sigma : c.sigmas) s.sigmas_mm.push_back(sigma * 1e3);
  s.ks = c.expansion_factors;
  s.seeds = c.seeds;
  s.ptm_nx = c.ptm_nx;
  s.ptm_ny = c.ptm_ny;
  s.ptm_variant = c.ptm_variant;
  s.samples = c.samples;
  s.sigma_base_mm = c.sigma_base * 1e3;
  for (double sigma : c.sensitivity_sigmas) s.sensitivity_mm.push_back(sigma * 1e3);
  s.mu = c.mu;
  s.rho = c.rho;
  s.velocity = c.velocity;
  s.permeability = c.permeability;
  s.beds = study_beds(c);
  return s;
}

struct Bed {
  std::string id, set, status, dir, message;
  double k = kNaN, sigma_mm = kNaN;
  long long seed = 0;
  json rec;
};

struct Model {
  std::string name, formula, status, note, whiteness;
  int number = 0;
  std::vector<double> p, se;
  double rss = kNaN, aic = kNaN, aicc = kNaN, delta = kNaN, weight = kNaN, zeta = kNaN, zeta_crit = kNaN;
  bool white = false, has_params = false, has_stats = false;
};

struct Fit {
  std::string quantity, source, best, note;
  std::vector<double> x, y;
  std::vector<Model> models;
  const Model* selected() const {
    for (const Model& m : models)
      if (m.name == best && m.has_params) return &m;
    return nullptr;
  }
  double eval(double s) const {
    const Model* m = selected();
    return m ? paper::evaluate(m->number, m->p, s) : kNaN;
  }
};

struct SetFits {
  std::string name;
  double k = kNaN;
  std::map<std::string, Fit> q;
  const Fit* find(const std::string& quantity) const {
    const auto it = q.find(quantity);
    return it == q.end() ? nullptr : &it->second;
  }
};

std::vector<SetFits> read_fits(const std::string& path, const StudyInfo& study) {
  const json j = read_json(path);
  if (!j.is_object() || !j.contains("sets") || !j["sets"].is_object()) fail(path + ": no object \"sets\"");
  if (j.value("x", std::string()) != "sigma_mm")
    fail(path + ": \"x\" must be \"sigma_mm\" (the report reads the fits as functions of sigma in mm)");
  std::vector<SetFits> sets;
  for (const auto& [name, sj] : j["sets"].items()) {
    const std::string where = path + ": sets." + name;
    if (!sj.is_object() || !sj.contains("quantities") || !sj["quantities"].is_object())
      fail(where + ": no object \"quantities\"");
    SetFits s;
    s.name = name;
    s.k = sj.contains("k") ? jnum(sj["k"], where + ".k") : kNaN;
    for (const auto& [qname, qj] : sj["quantities"].items()) {
      const std::string qw = where + ".quantities." + qname;
      if (!qj.is_object() || !qj.contains("x") || !qj.contains("y")) fail(qw + ": needs \"x\" and \"y\"");
      Fit f;
      f.quantity = qname;
      f.source = qj.value("source", std::string());
      f.note = qj.contains("note") && qj["note"].is_string() ? qj["note"].get<std::string>() : "";
      f.x = jnums(qj["x"], qw + ".x");
      f.y = jnums(qj["y"], qw + ".y");
      if (f.x.size() != f.y.size()) fail(qw + ": x and y differ in length");
      f.best = qj.contains("best") && qj["best"].is_string() ? qj["best"].get<std::string>() : "";
      if (qj.contains("models")) {
        if (!qj["models"].is_array()) fail(qw + ".models: not a list");
        for (const json& mj : qj["models"]) {
          Model m;
          m.name = mj.value("model", std::string());
          if (m.name.size() != 2 || m.name[0] != 'M' || m.name[1] < '1' || m.name[1] > '6')
            fail(qw + ".models: model '" + m.name + "' is not M1..M6");
          m.number = m.name[1] - '0';
          m.formula = mj.value("formula", std::string());
          m.status = mj.value("status", std::string());
          m.note = mj.contains("note") && mj["note"].is_string() ? mj["note"].get<std::string>() : "";
          m.whiteness =
              mj.contains("whiteness") && mj["whiteness"].is_string() ? mj["whiteness"].get<std::string>() : "";
          if (mj.contains("params") && mj["params"].is_array()) {
            m.p = jnums(mj["params"], qw + "." + m.name + ".params");
            m.has_params = true;
          }
          if (mj.contains("stderr") && mj["stderr"].is_array())
            m.se = jnums(mj["stderr"], qw + "." + m.name + ".stderr");
          m.rss = jnum_at(mj, "rss");
          m.aic = jnum_at(mj, "aic");
          m.aicc = jnum_at(mj, "aicc");
          m.delta = jnum_at(mj, "delta_aic");
          m.weight = jnum_at(mj, "weight");
          m.zeta = jnum_at(mj, "whiteness_zeta");
          m.zeta_crit = jnum_at(mj, "whiteness_critical");
          m.has_stats = mj.contains("aic");
          m.white = mj.contains("white") && mj["white"].is_boolean() && mj["white"].get<bool>();
          f.models.push_back(m);
        }
      }
      s.q[qname] = f;
    }
    sets.push_back(s);
  }
  // Study order of the sets (A before B as the description lists them), others after.
  std::vector<SetFits> ordered;
  for (double k : study.ks)
    for (auto& s : sets)
      if (s.name == set_name(k) && !s.name.empty()) {
        ordered.push_back(s);
        s.name.clear();
      }
  for (auto& s : sets)
    if (!s.name.empty()) ordered.push_back(s);
  return ordered;
}

// ------------------------------------------------------------------------------------------
// Text formatting
// ------------------------------------------------------------------------------------------

// The same without markup, for use inside a superscript: "1.54", "2.1e−5".
std::string num_flat(double v, int sig = 4) {
  if (!std::isfinite(v)) return num_markup(v, sig);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", sig, v);
  std::string r;
  for (char c : std::string(buf)) {
    if (c == '-')
      r += kMinus;
    else if (c != '+')
      r += c;
  }
  return r;
}

std::string num(double v, int sig = 4) { return rich_html(num_markup(v, sig)); }

// A fraction as percent with `decimals` decimals ("—" for NaN).
std::string pct(double fraction, int decimals = 2) {
  if (!std::isfinite(fraction)) return "\u2014";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, fraction * 100);
  std::string s = buf;
  if (s[0] == '-') s = kMinus + s.substr(1);
  return s;
}

// A fraction as percent with 3 significant digits (errors may be far below 0.01 %).
std::string pct3(double fraction) { return std::isfinite(fraction) ? num(fraction * 100, 3) : "\u2014"; }

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "\u2014";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s[0] == '-') s = kMinus + s.substr(1);
  return s;
}

// A fitted Table-2 function as label markup in sigma [mm]; zero coefficients are left out.
std::string function_markup(int model, const std::vector<double>& p) {
  const std::size_t need = model == 1 || model == 6 ? 2 : model == 3 ? 4 : 3;
  if (model < 1 || model > 6 || p.size() < need) return "\u2014";
  std::string s = num_markup(p[0]);
  auto term = [&](double c, const std::string& tail) {
    if (c == 0) return;
    s += (c < 0 ? " " + kMinus + " " : " + ") + num_markup(std::fabs(c)) + tail;
  };
  switch (model) {
    case 1:
      term(p[1], "\u03c3");
      break;
    case 2:
      term(p[1], "\u03c3");
      term(p[2], "\u03c3^{2}");
      break;
    case 3:
      term(p[1], "\u03c3");
      term(p[2], "\u03c3^{2}");
      term(p[3], "\u03c3^{3}");
      break;
    case 4:
      term(p[1], "\u00b7e^{" + num_flat(p[2]) + "\u03c3}");
      break;
    case 5:
      term(p[1], "\u00b7\u03c3^{" + num_flat(p[2]) + "}");
      break;
    case 6:
      term(p[1], "/\u03c3");
      break;
  }
  return s;
}

std::string html_function(int model, const std::vector<double>& p) { return rich_html(function_markup(model, p)); }

// ------------------------------------------------------------------------------------------
// What the quantities are
// ------------------------------------------------------------------------------------------

struct QuantityInfo {
  std::string key, symbol, name, unit, figure;
};

const std::vector<QuantityInfo>& quantity_infos() {
  static const std::vector<QuantityInfo> list = {
      {"porosity", "\u03c6_{box}",
       "porosity 1 \u2212 V_{s}/V_{box} of the container (REM; the paper's \u201cDEM\u201d porosity)", "\u2013",
       "Fig. 7"},
      {"lc", "l_{c}", "characteristic length (V/2)^{1/3}", "m", "Fig. 8"},
      {"porosity_bbox", "\u03c6_{bbox}", "porosity 1 \u2212 V_{s}/V_{bbox} from the positions (PathFinder's way)",
       "\u2013", "Fig. 9"},
      {"Vs", "V_{s}", "solid volume", "m^{3}", "Fig. 10"},
      {"Vp", "V_{p}", "pore volume", "m^{3}", "Fig. 11"},
      {"V", "V", "total volume", "m^{3}", "Fig. 12"},
      {"Sp", "S_{p}", "inner surface", "m^{2}", "Fig. 13"},
      {"S0_kozeny", "S_{0,Kozeny}", "Kozeny specific surface S_{p}/V", "1/m", "Fig. 14"},
      {"S0_carman", "S_{0,Carman}", "Carman specific surface S_{p}/V_{s}", "1/m", "Fig. 15"},
      {"tau", "\u03c4", "geometric tortuosity (PTM, mean over the grid)", "\u2013", "Fig. 17"},
      {"tau_core", "\u03c4_{core}", "geometric tortuosity of the core paths (away from the wall layers)", "\u2013", ""},
      {"K", "K", "pore-network permeability (inlet flux, wall-to-wall pressure drop)", "m^{2}", ""},
      {"K_interior", "K_{interior}", "pore-network permeability from the interior pressure gradient", "m^{2}", ""},
      {"K_core", "K_{core}", "pore-network permeability of the core, away from the lateral walls", "m^{2}", ""},
      {"tau_shortest", "\u03c4_{sp}", "shortest-path geometric tortuosity of the pore network", "\u2013", ""},
      {"K_over_ergun", "K/K_{Ergun}", "pore-network K over Ergun's", "\u2013", ""},
      {"K_over_kozeny_carman", "K/K_{KC}", "pore-network K over Kozeny\u2013Carman's (180)", "\u2013", ""},
      {"K_over_kozeny_carman_paper", "K/K_{KC,paper}", "pore-network K over the paper's Kozeny\u2013Carman",
       "\u2013", ""},
      {"ergun_constant", "c_{Ergun}", "Ergun's constant that matches K (150 K_{Ergun}/K)", "\u2013", ""},
      {"kozeny_constant", "c_{KC}", "Kozeny\u2013Carman's constant that matches K (180 K_{KC}/K)", "\u2013", ""},
      {"kozeny_paper_constant", "C_{KC,paper}", "the paper's C that matches K (5 K_{KC,paper}/K)", "\u2013", ""},
  };
  return list;
}

QuantityInfo info_of(const std::string& q) {
  const bool direct = q.rfind("direct_", 0) == 0;
  const std::string base = direct ? q.substr(7) : q;
  for (const QuantityInfo& i : quantity_infos())
    if (i.key == base) {
      QuantityInfo r = i;
      if (direct) {
        r.key = q;
        r.name = "direct " + i.name + " (from the distribution)";
        r.figure = "Table 3";
      }
      return r;
    }
  return {q, q, q, "", ""};
}

std::string axis_label(const QuantityInfo& i) { return i.symbol + " [" + i.unit + "]"; }

// ------------------------------------------------------------------------------------------
// The report
// ------------------------------------------------------------------------------------------

struct Context {
  std::string dir;
  StudyInfo study;
  std::vector<Bed> beds;  // with a record, study order
  std::vector<std::string> not_done;
  TextTable results, sensitivity, closures;
  std::vector<SetFits> sets;

  const SetFits* set(const std::string& name) const {
    for (const SetFits& s : sets)
      if (s.name == name) return &s;
    return nullptr;
  }
};

bool near(double a, double b, double rel = 1e-6) {
  return std::fabs(a - b) <= rel * std::max(std::fabs(a), std::fabs(b));
}

// Whether this run's values of quantity q can be set next to the paper's (same setup), and why not.
bool comparable(const Context& c, const std::string& q, std::string* why) {
  const std::string base = q.rfind("direct_", 0) == 0 ? q.substr(7) : q;
  std::vector<std::string> diffs;
  if (!near(c.study.porosity, paper::kPorosity))
    diffs.push_back("\u03c6_{e} = " + num_markup(c.study.porosity) + " (paper 0.413)");
  const bool porosity_only = base == "porosity" || base == "porosity_bbox";
  if (!porosity_only && !near(c.study.d_mean * 1e3, paper::kDMeanMm))
    diffs.push_back("d_{e} = " + num_markup(c.study.d_mean * 1e3) + " mm (paper 6.072 mm)");
  const bool intensive =
      porosity_only || base == "S0_kozeny" || base == "S0_carman" || base == "tau" || base == "tau_core";
  if (!intensive) {
    if (c.study.n_particles != paper::kParticles)
      diffs.push_back("N = " + std::to_string(c.study.n_particles) + " (paper 10 000)");
    if (c.study.n_fractions != paper::kFractions)
      diffs.push_back("n_{f} = " + std::to_string(c.study.n_fractions) + " (paper 101)");
  }
  if (why) {
    why->clear();
    for (const auto& d : diffs) *why += (why->empty() ? "" : ", ") + d;
  }
  return diffs.empty();
}

std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(n == 1 ? lo : lo + (hi - lo) * i / (n - 1));
  return v;
}

std::vector<double> unique_sorted(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return near(a, b, 1e-9); }), v.end());
  return v;
}

struct Style {
  std::string color;
  svg::Marker marker;
};

Style set_style(std::size_t i) {
  static const svg::Marker markers[] = {svg::Marker::Circle, svg::Marker::Triangle, svg::Marker::Square,
                                        svg::Marker::Diamond};
  return {svg::palette(i), markers[i % 4]};
}

svg::Marker seed_marker(std::size_t i) {
  static const svg::Marker markers[] = {svg::Marker::Circle,  svg::Marker::Square, svg::Marker::Triangle,
                                        svg::Marker::Diamond, svg::Marker::Cross,  svg::Marker::Plus};
  return markers[i % 6];
}

std::string set_label(const SetFits& s) {
  return "set " + s.name + (std::isfinite(s.k) ? " (k = " + num_markup(s.k, 3) + ")" : "");
}

std::string figure(const std::string& id, const std::string& body, const std::string& caption,
                   const std::string& cls = "") {
  return "<figure id=\"" + id + "\"" + (cls.empty() ? "" : " class=\"" + cls + "\"") + ">" + body + "<figcaption>" +
         caption + "</figcaption></figure>\n";
}

// The fitted curve of a set's selected model over [lo, hi].
svg::Series fit_curve(const Fit& f, double lo, double hi, const std::string& label, const std::string& color) {
  svg::Series s;
  s.kind = svg::Series::Kind::Line;
  s.label = label;
  s.color = color;
  s.width = 1.8;
  s.affects_range = false;
  for (double x : linspace(lo, hi, 241)) {
    s.x.push_back(x);
    s.y.push_back(f.eval(x));
  }
  return s;
}

svg::Series paper_curve(const paper::Function& pf, double lo, double hi) {
  svg::Series s;
  s.kind = svg::Series::Kind::Line;
  s.label = "paper " + pf.label + (pf.quantity.rfind("direct_", 0) == 0 ? "" : " (set A)");
  s.color = "#000";
  s.dash = "7 4";
  s.width = 1.6;
  for (double x : linspace(lo, hi, 241)) {
    s.x.push_back(x);
    s.y.push_back(paper::evaluate(pf.model, pf.params, x));
  }
  return s;
}

double min_of(const std::vector<double>& v) {
  double m = kNaN;
  for (double x : v)
    if (std::isfinite(x) && !(x >= m)) m = x;
  return m;
}
double max_of(const std::vector<double>& v) {
  double m = kNaN;
  for (double x : v)
    if (std::isfinite(x) && !(x <= m)) m = x;
  return m;
}

// A quantity against sigma: points per set, the selected fit per set, the direct values and the
// paper's function (Figs. 7-15).
std::string quantity_figure(const Context& c, const std::string& q, const std::string& id) {
  const QuantityInfo info = info_of(q);
  svg::Chart ch;
  ch.x_label = "\u03c3 [mm]";
  ch.y_label = axis_label(info);
  std::vector<svg::Series> points, curves;
  std::vector<double> all_x, all_y;
  std::string fits_text;
  for (std::size_t i = 0; i < c.sets.size(); ++i) {
    const Fit* f = c.sets[i].find(q);
    if (!f || f->x.empty()) continue;
    const Style st = set_style(i);
    svg::Series p;
    p.label = set_label(c.sets[i]);
    p.x = f->x;
    p.y = f->y;
    p.color = st.color;
    p.marker = st.marker;
    p.hollow = i % 2 == 1;
    points.push_back(p);
    all_x.insert(all_x.end(), f->x.begin(), f->x.end());
    all_y.insert(all_y.end(), f->y.begin(), f->y.end());
    const Model* m = f->selected();
    if (m) {
      curves.push_back(
          fit_curve(*f, min_of(f->x), max_of(f->x), "set " + c.sets[i].name + " fit " + m->name, st.color));
      fits_text += (fits_text.empty() ? "" : "; ") + std::string("set ") + escape(c.sets[i].name) + ": " + m->name +
                   ", " + html_function(m->number, m->p);
    } else {
      fits_text +=
          (fits_text.empty() ? "" : "; ") + std::string("set ") + escape(c.sets[i].name) + ": no model selected";
    }
  }
  if (points.empty())
    return figure(id, "<p class=\"note\">No data for " + escape(q) + " in fits.json.</p>",
                  "<b>" + escape(info.figure) + ".</b> " + rich_html(info.name) + ": no data.");
  const double xlo = min_of(all_x), xhi = max_of(all_x);
  // The direct values (the distribution), one line.
  if (q.rfind("direct_", 0) != 0) {
    for (const SetFits& s : c.sets) {
      const Fit* d = s.find("direct_" + q);
      if (!d || d->x.empty()) continue;
      std::vector<std::pair<double, double>> xy;
      for (std::size_t i = 0; i < d->x.size(); ++i) xy.emplace_back(d->x[i], d->y[i]);
      std::sort(xy.begin(), xy.end());
      svg::Series line;
      line.kind = svg::Series::Kind::Line;
      line.label = "direct (distribution, " + info.symbol + " at \u03c6_{e})";
      line.color = "#888";
      line.dash = "2 3";
      line.width = 1.4;
      double last = kNaN;
      for (const auto& [x, y] : xy) {
        if (near(x, last, 1e-9)) continue;
        last = x;
        line.x.push_back(x);
        line.y.push_back(y);
      }
      curves.push_back(line);
      break;
    }
  }
  if (q == "porosity" || q == "porosity_bbox") {
    svg::Series t;
    t.kind = svg::Series::Kind::Line;
    t.label = "target \u03c6_{e} = " + num_markup(c.study.porosity);
    t.color = "#555";
    t.dash = "1 4";
    t.width = 1.4;
    t.x = {xlo, xhi};
    t.y = {c.study.porosity, c.study.porosity};
    curves.push_back(t);
  }
  std::string paper_text;
  if (const paper::Function* pf = paper::function_for(q)) {
    std::string why;
    const bool same = comparable(c, q, &why);
    svg::Series pc = paper_curve(*pf, std::min(0.0, xlo), std::max(xhi, 0.0));
    const double plo = min_of(pc.y), phi = max_of(pc.y), dlo = min_of(all_y), dhi = max_of(all_y);
    const double span = std::max(dhi - dlo, 1e-12 * std::fabs(dhi));
    const bool overlaps = phi >= dlo - 0.5 * span && plo <= dhi + 0.5 * span;
    pc.affects_range = same;
    if (same || overlaps) {
      curves.push_back(pc);
      paper_text = " Dashed: the paper's " + escape(pf->label) + ", " + rich_html(info.symbol) + " = " +
                   rich_html(pf->printed) + (pf->quantity.rfind("direct_", 0) == 0 ? "" : " (set A)") + ".";
      if (!same) paper_text += " Not comparable: " + rich_html(why) + ".";
    } else {
      const std::string unit = info.unit == "\u2013" ? "" : " " + info.unit;
      paper_text = " The paper's " + escape(pf->label) + " (" + rich_html(pf->printed) + ", values " + num(plo) +
                   "\u2013" + num(phi) + rich_html(unit) + ") lies outside this plot: " + rich_html(why) + ".";
      ch.note = "paper " + pf->label + " (" + num_markup(plo) + " \u2013 " + num_markup(phi) + unit +
                ") is outside this range: see the caption";
    }
  }
  ch.series = curves;
  ch.series.insert(ch.series.end(), points.begin(), points.end());
  const std::string caption = "<b>" + escape(info.figure.empty() ? "Figure" : info.figure) +
                              (info.figure.empty() ? "" : " (paper)") + ".</b> " + rich_html(info.name) + " " +
                              rich_html(info.symbol) + " [" + rich_html(info.unit) +
                              "] against \u03c3 [mm]: every bed of this run (points per set), the model " +
                              "selected by AIC per set (solid: " + fits_text + ")." + paper_text;
  return figure(id, svg::render(ch), caption);
}

std::vector<std::size_t> rows_where_set(const TextTable& t, int set_col, const std::string& set) {
  std::vector<std::size_t> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (t.text(r, set_col) == set) out.push_back(r);
  return out;
}

// tau or tau_core against sigma per set and seed (Fig. 17).
std::string tau_figure(const Context& c, const std::string& q, const std::string& column, const std::string& id) {
  const TextTable& t = c.results;
  const int set_col = t.require("set"), seed_col = t.require("seed"), s_col = t.require("sigma_mm"),
            v_col = t.require(column);
  const QuantityInfo info = info_of(q);
  svg::Chart ch;
  ch.x_label = "\u03c3 [mm]";
  ch.y_label = axis_label(info);
  std::vector<svg::Series> points, curves;
  std::vector<double> all_x;
  std::string fits_text;
  for (std::size_t i = 0; i < c.sets.size(); ++i) {
    const Style st = set_style(i);
    std::map<long long, svg::Series> by_seed;
    for (std::size_t r : rows_where_set(t, set_col, c.sets[i].name)) {
      const long long seed = static_cast<long long>(t.number(r, seed_col));
      svg::Series& s = by_seed[seed];
      s.x.push_back(t.number(r, s_col));
      s.y.push_back(t.number(r, v_col));
      all_x.push_back(s.x.back());
    }
    std::size_t j = 0;
    for (auto& [seed, s] : by_seed) {
      s.label = c.sets[i].name + std::to_string(seed);
      s.color = st.color;
      s.marker = seed_marker(j++);
      s.hollow = i % 2 == 1;
      points.push_back(s);
    }
    const Fit* f = c.sets[i].find(q);
    if (f && f->selected() && !f->x.empty()) {
      const Model* m = f->selected();
      curves.push_back(
          fit_curve(*f, min_of(f->x), max_of(f->x), "set " + c.sets[i].name + " fit " + m->name, st.color));
      fits_text += (fits_text.empty() ? "" : "; ") + std::string("set ") + escape(c.sets[i].name) + ": " + m->name +
                   ", " + html_function(m->number, m->p);
    }
  }
  const double xlo = min_of(all_x), xhi = max_of(all_x);
  const paper::Function* eq20 = paper::function_for("tau");
  std::string why;
  const bool same = comparable(c, "tau", &why);
  if (eq20 && std::isfinite(xlo)) {
    svg::Series pc = paper_curve(*eq20, std::min(0.0, xlo), xhi);
    // tau is dimensionless and of one size in any bed: Eq. 20 is always drawn in full for tau.
    pc.affects_range = q == "tau";
    std::vector<double> ys;
    for (const svg::Series& p : points) ys.insert(ys.end(), p.y.begin(), p.y.end());
    const double dlo = min_of(ys), dhi = max_of(ys), plo = min_of(pc.y), phi = max_of(pc.y);
    if (q == "tau" || (phi >= dlo && plo <= dhi))
      curves.push_back(pc);
    else if (std::isfinite(dlo))
      ch.note = "paper Eq. 20 (" + num_markup(plo) + " \u2013 " + num_markup(phi) + ") is outside this range";
  }
  ch.series = curves;
  ch.series.insert(ch.series.end(), points.begin(), points.end());
  std::string caption;
  if (q == "tau")
    caption =
        "<b>Fig. 17 (paper).</b> Geometric tortuosity \u03c4 [\u2013] (PTM mean over the " +
        std::to_string(c.study.ptm_nx) + " \u00d7 " + std::to_string(c.study.ptm_ny) +
        " grid of start points) against \u03c3 [mm] for every set and seed (A1 = set A, seed 1, as in the paper); " +
        "solid: the model selected by AIC per set (" + (fits_text.empty() ? "none" : fits_text) +
        "); dashed: the paper's Eq. 20, \u03c4 = 1.208 + 0.006e<sup>1.54\u03c3</sup> (set A; the paper says it fits "
        "set B too)." +
        (same ? "" : " Not the paper's setup: " + rich_html(why) + ".");
  else
    caption = "<b>\u03c4<sub>core</sub> (beyond the paper; compare Fig. 17).</b> Mean tortuosity of the core paths " +
              std::string(
                  "(between the wall layers of the bed) [\u2013] against \u03c3 [mm] per set and seed; solid: the "
                  "selected model (") +
              (fits_text.empty() ? "none" : fits_text) + "); dashed: the paper's Eq. 20 for \u03c4, for reference.";
  return figure(id, svg::render(ch), caption);
}

// One bed per sigma target: status OK, in the given set and seed, sigma nearest to `target`.
const Bed* nearest_bed(const Context& c, const std::string& set, long long seed, double target,
                       const std::set<std::string>& exclude = {}) {
  const Bed* best = nullptr;
  for (const Bed& b : c.beds) {
    if (b.set != set || b.seed != seed || b.status != "PB_OK" || exclude.count(b.id)) continue;
    if (!best || std::fabs(b.sigma_mm - target) < std::fabs(best->sigma_mm - target)) best = &b;
  }
  return best;
}

// The set shown where the paper shows set A: A if the run has it, else the first.
std::string main_set(const Context& c) {
  for (const SetFits& s : c.sets)
    if (s.name == "A") return "A";
  if (!c.sets.empty()) return c.sets.front().name;
  return c.beds.empty() ? "" : c.beds.front().set;
}

// The plain statement on the two tau measures and their trends (report_tau_verdict.h).
std::string tau_verdict_paragraph(const Context& c) {
  const TextTable& t = c.results;
  tau_verdict::Input in;
  in.set = main_set(c);
  in.ptm_variant = c.study.ptm_variant;
  const int set_col = t.require("set"), s_col = t.require("sigma_mm"), mean_col = t.require("tau_mean"),
            core_col = t.require("tau_core_mean");
  for (std::size_t r : rows_where_set(t, set_col, in.set)) {
    in.sigma_mm.push_back(t.number(r, s_col));
    in.tau_mean.push_back(t.number(r, mean_col));
    in.tau_core.push_back(t.number(r, core_col));
  }
  if (const paper::Function* eq20 = paper::function_for("tau"))
    in.paper_tau = [eq20](double sigma_mm) { return paper::evaluate(eq20->model, eq20->params, sigma_mm); };
  return tau_verdict::paragraph(in);
}

long long first_seed(const Context& c, const std::string& set) {
  for (long long s : c.study.seeds)
    for (const Bed& b : c.beds)
      if (b.set == set && b.seed == s && b.status == "PB_OK") return s;
  return c.study.seeds.empty() ? 1 : c.study.seeds.front();
}

// tau.svg of a bed as inline SVG (prolog and namespace declarations stripped, a viewBox added so
// that it scales); `problem` tells why it could not be inlined.
std::string inline_svg(const std::string& path, std::string& problem) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    problem = "no tau.svg";
    return "";
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  const auto start = s.find("<svg");
  const auto end = s.rfind("</svg>");
  if (start == std::string::npos || end == std::string::npos || end < start) {
    problem = "tau.svg is not an SVG document";
    return "";
  }
  s = s.substr(start, end + 6 - start);
  for (const char* bad : {"<script", "href=", "url(", "<foreignObject", "<image"})
    if (s.find(bad) != std::string::npos) {
      problem = std::string("tau.svg contains ") + bad + ", not inlined";
      return "";
    }
  const auto tag_end = s.find('>');
  std::string tag = s.substr(0, tag_end);
  for (const char* ns : {" xmlns=\"http://www.w3.org/2000/svg\"", " xmlns:xlink=\"http://www.w3.org/1999/xlink\""}) {
    const auto p = tag.find(ns);
    if (p != std::string::npos) tag.erase(p, std::string(ns).size());
  }
  auto attr = [&](const std::string& name) {
    const auto p = tag.find(" " + name + "=\"");
    if (p == std::string::npos) return std::string();
    const auto q = tag.find('"', p + name.size() + 3);
    return tag.substr(p + name.size() + 3, q - (p + name.size() + 3));
  };
  if (attr("viewBox").empty()) {
    const std::string w = attr("width"), h = attr("height");
    if (!w.empty() && !h.empty()) tag += " viewBox=\"0 0 " + w + " " + h + "\"";
  }
  tag += " class=\"taumap\"";
  std::string out = tag + s.substr(tag_end);
  // Any other xmlns (e.g. on inner elements) would also name a URL: drop them.
  for (std::size_t p; (p = out.find(" xmlns=\"http://www.w3.org/2000/svg\"")) != std::string::npos;)
    out.erase(p, std::string(" xmlns=\"http://www.w3.org/2000/svg\"").size());
  return out;
}

std::string map_cell(const Context& c, const Bed* b) {
  if (!b) return "<div class=\"map\"><p class=\"note\">no bed</p></div>";
  std::string problem;
  const std::string body = inline_svg(b->dir + "/tau.svg", problem);
  char sig[32];
  std::snprintf(sig, sizeof sig, "%.4g", b->sigma_mm);
  const std::string title = "<div class=\"maptitle\">" + escape(b->id) + ": \u03c3 = " + sig +
                            " mm, \u03c4 = " + num(jnum_at(b->rec.value("ptm", json::object()), "tau_mean")) + "</div>";
  (void)c;
  if (body.empty()) return "<div class=\"map\">" + title + "<p class=\"note bad\">" + escape(problem) + "</p></div>";
  return "<div class=\"map\">" + title + body + "</div>";
}

std::string maps_figures(const Context& c) {
  const std::string set = main_set(c);
  const long long seed1 = first_seed(c, set);
  std::string out;
  auto row = [&](long long seed) {
    const Bed* a = nearest_bed(c, set, seed, 0.1);
    const Bed* b = nearest_bed(c, set, seed, 1.1, a ? std::set<std::string>{a->id} : std::set<std::string>{});
    return "<div class=\"maps-row\">" + map_cell(c, a) + map_cell(c, b) + "</div>";
  };
  out += figure(
      "fig-tau-maps", row(seed1),
      "<b>Fig. 16 (paper).</b> Geometric tortuosity maps \u03c4 [\u2013] over the start grid of the bottom plane, "
      "set " +
          escape(set) + ", seed " + std::to_string(seed1) +
          ": the beds nearest to \u03c3 = 0.1 mm (left) and 1.1 mm (right); the paper shows A1. "
          "Patches of equal \u03c4 are start points sharing one pore channel. Each map has its own colour scale (bar "
          "at its right).",
      "maps");
  std::string rows;
  int n = 0;
  for (long long s : c.study.seeds) {
    if (s == seed1) continue;
    if (!nearest_bed(c, set, s, 0.1)) continue;
    rows += row(s);
    ++n;
  }
  if (n == 0)
    rows = "<p class=\"note\">This run has one seed of set " + escape(set) +
           " only: Fig. 16 above is its whole Fig. 18.</p>";
  out += figure(
      "fig-tau-maps-seeds", rows,
      "<b>Fig. 18 (paper).</b> Tortuosity maps of the other seeds of set " + escape(set) +
          " (one row per seed; \u03c3 \u2248 0.1 mm left, 1.1 mm right). The maps differ from seed to seed while "
          "the mean trend of Fig. 17 stays.",
      "maps");
  return out;
}

// PSD requested vs realised (Fig. 4) and the mean diameter (Fig. 6).
std::string psd_figures(const Context& c) {
  const std::string set = main_set(c);
  const long long seed = first_seed(c, set);
  std::string charts;
  std::set<std::string> shown;
  std::string caption_beds;
  for (double target : {1.0, 0.5}) {
    const Bed* b = nullptr;
    for (const Bed& x : c.beds) {
      if (x.set != set || x.seed != seed || x.status != "PB_OK" || shown.count(x.id)) continue;
      if (!x.rec.contains("psd") || !x.rec["psd"].is_object()) continue;
      if (!b || std::fabs(x.sigma_mm - target) < std::fabs(b->sigma_mm - target)) b = &x;
    }
    if (!b) continue;
    shown.insert(b->id);
    const json& psd = b->rec["psd"];
    const std::string where = b->dir + "/record.json: psd";
    if (!psd.contains("diameters") || !psd.contains("requested") || !psd.contains("realised"))
      fail(where + ": needs diameters, requested and realised");
    std::vector<double> d = jnums(psd["diameters"], where + ".diameters");
    const std::vector<double> req = jnums(psd["requested"], where + ".requested");
    const std::vector<double> rea = jnums(psd["realised"], where + ".realised");
    if (req.size() != d.size() || rea.size() != d.size()) fail(where + ": lists of different lengths");
    for (double& x : d) x *= 1e3;
    double n_req = 0, n_rea = 0, m_req = 0, m_rea = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      n_req += req[i];
      n_rea += rea[i];
      m_req += req[i] * d[i];
      m_rea += rea[i] * d[i];
    }
    svg::Chart ch;
    char title[96];
    std::snprintf(title, sizeof title, "%s, \u03c3 = %.4g mm", b->id.c_str(), b->sigma_mm);
    ch.title = title;
    ch.x_label = "d [mm]";
    ch.y_label = "n_{p} [\u2013]";
    ch.width = 520;
    ch.height = 340;
    ch.y_include_zero = true;
    svg::Series r;
    r.kind = svg::Series::Kind::Step;
    r.label = "requested (" + num_markup(n_req, 6) + " particles)";
    r.color = "#8a8a8a";
    r.fill = "#dcdcdc";
    r.width = 1.0;
    r.x = d;
    r.y = req;
    svg::Series p;
    p.kind = svg::Series::Kind::Step;
    p.label = "realised (" + num_markup(n_rea, 6) + ")";
    p.color = set_style(0).color;
    p.width = 1.6;
    p.x = d;
    p.y = rea;
    ch.series = {r, p};
    charts += svg::render(ch);
    const double scale = jnum_at(psd, "scale");
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s: mean d %.5g mm requested, %.5g mm realised", b->id.c_str(),
                  n_req > 0 ? m_req / n_req : kNaN, n_rea > 0 ? m_rea / n_rea : kNaN);
    caption_beds += (caption_beds.empty() ? "" : "; ") + escape(buf) +
                    (std::isfinite(scale) ? " (REM radius scale " + num(scale, 8) + ")" : "");
  }
  std::string out;
  if (charts.empty())
    charts = "<p class=\"note\">No bed of set " + escape(set) + " has a particle size distribution in its record.</p>";
  out += figure(
      "fig-psd", "<div class=\"pair\">" + charts + "</div>",
      "<b>Fig. 4 (paper).</b> Particle size distribution of a bed, number of particles n<sub>p</sub> [\u2013] per bin "
      "against the bin diameter d [mm]: requested (the floored counts of the Gaussian, grey) and realised "
      "(the packed bed's diameters divided by the REM radius scale, binned on the requested bins). " +
          caption_beds +
          ". The paper's DEM (A1, \u03c3 = 1.0 mm) distorted the distribution; "
          "porebed's REM grows all radii by one factor, so the shape is kept.",
      "wide");

  // Fig. 6: mean diameter.
  const TextTable& t = c.results;
  const int set_col = t.require("set"), s_col = t.require("sigma_mm"), d_col = t.find("d_mean"),
            dd_col = t.find("direct_d_mean");
  svg::Chart ch;
  ch.x_label = "\u03c3 [mm]";
  ch.y_label = "mean diameter [mm]";
  std::vector<svg::Series> pts;
  std::string drops;
  std::vector<double> xs;
  for (std::size_t i = 0; i < c.sets.size() && d_col >= 0; ++i) {
    svg::Series p;
    p.label = set_label(c.sets[i]) + ", packed bed";
    p.color = set_style(i).color;
    p.marker = set_style(i).marker;
    p.hollow = i % 2 == 1;
    double worst = kNaN;
    for (std::size_t r : rows_where_set(t, set_col, c.sets[i].name)) {
      const double d = t.number(r, d_col) * 1e3;
      p.x.push_back(t.number(r, s_col));
      p.y.push_back(d);
      xs.push_back(p.x.back());
      const double drop = 1 - d / (c.study.d_mean * 1e3);
      if (std::isfinite(drop) && !(drop <= worst)) worst = drop;
    }
    if (p.x.empty()) continue;
    pts.push_back(p);
    drops += (drops.empty() ? "" : ", ") + std::string("set ") + escape(c.sets[i].name) + " " + pct3(worst) + " %";
  }
  std::vector<svg::Series> lines;
  if (!xs.empty()) {
    svg::Series de;
    de.kind = svg::Series::Kind::Line;
    de.label = "d_{e} = " + num_markup(c.study.d_mean * 1e3) + " mm";
    de.color = "#555";
    de.dash = "1 4";
    de.x = {min_of(xs), max_of(xs)};
    de.y = {c.study.d_mean * 1e3, c.study.d_mean * 1e3};
    lines.push_back(de);
    if (dd_col >= 0) {
      std::vector<std::pair<double, double>> xy;
      for (std::size_t r = 0; r < t.rows.size(); ++r) xy.emplace_back(t.number(r, s_col), t.number(r, dd_col) * 1e3);
      std::sort(xy.begin(), xy.end());
      svg::Series dl;
      dl.kind = svg::Series::Kind::Line;
      dl.label = "requested distribution (floored counts)";
      dl.color = "#888";
      dl.dash = "2 3";
      double last = kNaN;
      for (const auto& [x, y] : xy) {
        if (near(x, last, 1e-9)) continue;
        last = x;
        dl.x.push_back(x);
        dl.y.push_back(y);
      }
      lines.push_back(dl);
    }
  }
  ch.series = lines;
  ch.series.insert(ch.series.end(), pts.begin(), pts.end());
  {  // at least -1 % .. +0.5 % around d_e, so that noise does not look like a trend (the paper: up to 2 %)
    double lo = 0.99 * c.study.d_mean * 1e3, hi = 1.005 * c.study.d_mean * 1e3;
    for (const svg::Series& p : pts) {
      lo = std::min(lo, min_of(p.y));
      hi = std::max(hi, max_of(p.y));
    }
    ch.y_min = lo - 0.05 * (hi - lo);
    ch.y_max = hi + 0.05 * (hi - lo);
  }
  out += figure("fig-dmean", pts.empty() ? "<p class=\"note\">results.csv has no d_mean column.</p>" : svg::render(ch),
                "<b>Fig. 6 (paper).</b> Number-mean diameter of the packed beds [mm] against \u03c3 [mm]. Largest drop "
                "below d<sub>e</sub>, 1 \u2212 d<sub>mean</sub>/d<sub>e</sub>: " +
                    (drops.empty() ? std::string("\u2014") : drops) + "; the paper (A1): at most 2 %.");
  return out;
}

// tau(phi): this run's beds against the correlations (Fig. 19), and a table of the correlations.
std::string correlation_figure(const Context& c) {
  const TextTable& t = c.results;
  const int set_col = t.require("set"), phi_col = t.require("porosity_bbox"), tau_col = t.require("tau_mean");
  std::vector<double> phis, taus;
  std::vector<svg::Series> points, curves;
  for (std::size_t i = 0; i < c.sets.size(); ++i) {
    svg::Series p;
    p.label = set_label(c.sets[i]) + " beds";
    p.color = set_style(i).color;
    p.marker = set_style(i).marker;
    p.hollow = i % 2 == 1;
    for (std::size_t r : rows_where_set(t, set_col, c.sets[i].name)) {
      p.x.push_back(t.number(r, phi_col));
      p.y.push_back(t.number(r, tau_col));
      if (std::isfinite(p.x.back()) && std::isfinite(p.y.back())) {
        phis.push_back(p.x.back());
        taus.push_back(p.y.back());
      }
    }
    if (!p.x.empty()) points.push_back(p);
    // This run's parametric (phi(sigma), tau(sigma)) from the two fits.
    const Fit* fp = c.sets[i].find("porosity_bbox");
    const Fit* ft = c.sets[i].find("tau");
    if (fp && ft && fp->selected() && ft->selected() && !ft->x.empty()) {
      svg::Series l;
      l.kind = svg::Series::Kind::Line;
      l.label = "set " + c.sets[i].name + " fits (\u03c6(\u03c3), \u03c4(\u03c3))";
      l.color = set_style(i).color;
      l.width = 1.8;
      for (double s : linspace(min_of(ft->x), max_of(ft->x), 121)) {
        l.x.push_back(fp->eval(s));
        l.y.push_back(ft->eval(s));
      }
      curves.push_back(l);
    }
  }
  double lo = min_of(phis), hi = max_of(phis);
  if (!std::isfinite(lo)) {
    lo = c.study.porosity - 0.02;
    hi = c.study.porosity + 0.02;
  }
  std::string why;
  const bool same = comparable(c, "porosity_bbox", &why);
  if (same) {  // the paper's phi(sigma) of Eq. 13 spans 0.4108-0.4138
    lo = std::min(lo, 0.4105);
    hi = std::max(hi, 0.414);
  }
  const double pad = std::max(0.01, 0.2 * (hi - lo));
  lo = std::max(0.01, lo - pad);
  hi = std::min(0.99, hi + pad);
  // The paper's parametric Eq. 13 / Eq. 20.
  {
    const paper::Function* e13 = paper::function_for("porosity_bbox");
    const paper::Function* e20 = paper::function_for("tau");
    svg::Series l;
    l.kind = svg::Series::Kind::Line;
    l.label = "paper Eqs. 13 & 20 (\u03c3 = 0\u20131.15 mm)";
    l.color = "#000";
    l.dash = "7 4";
    l.width = 1.8;
    for (double s : linspace(0, 1.15, 116)) {
      l.x.push_back(paper::evaluate(e13->model, e13->params, s));
      l.y.push_back(paper::evaluate(e20->model, e20->params, s));
    }
    curves.push_back(l);
  }
  std::string rows;
  const int32_t n = pb_tortuosity_correlation_count();
  const std::vector<double> grid = linspace(lo, hi, 81);
  static const char* dashes[] = {"", "5 3", "2 2", "8 3 2 3"};
  double max_change = 0;
  for (int32_t i = 0; i < n; ++i) {
    auto text = [&](int32_t field) {
      const char* s = pb_tortuosity_correlation_text(i, field);
      return std::string(s ? s : "");
    };
    const std::string key = text(PB_CORRELATION_KEY), name = text(PB_CORRELATION_NAME),
                      kind = text(PB_CORRELATION_KIND);
    double pmin = kNaN, pmax = kNaN, par = kNaN;
    pb_tortuosity_correlation_range(i, &pmin, &pmax, &par, nullptr, nullptr);
    svg::Series l;
    l.kind = svg::Series::Kind::Line;
    l.label = name + " (" + kind + ")";
    // Colours 2..9 of the palette (0 and 1 are the sets), a dash pattern per round of them.
    l.color = svg::palette(2 + static_cast<std::size_t>(i) % 8);
    l.dash = kind == "geometric" ? "" : dashes[1 + (static_cast<std::size_t>(i) / 8) % 3];
    l.width = kind == "geometric" ? 2.6 : 1.2;
    double tlo = kNaN, thi = kNaN;
    for (double phi : grid) {
      double tau = kNaN;
      if (!(phi > pmin && phi < pmax) || pb_tortuosity_correlation_eval(key.c_str(), phi, &tau) != PB_OK) tau = kNaN;
      l.x.push_back(phi);
      l.y.push_back(tau);
    }
    double at_lo = kNaN, at_hi = kNaN;
    const double rlo = min_of(phis), rhi = max_of(phis);
    if (std::isfinite(rlo) && rlo > pmin && rhi < pmax) {
      pb_tortuosity_correlation_eval(key.c_str(), rlo, &at_lo);
      pb_tortuosity_correlation_eval(key.c_str(), rhi, &at_hi);
    }
    tlo = at_lo;
    thi = at_hi;
    if (std::isfinite(tlo) && std::isfinite(thi)) max_change = std::max(max_change, std::fabs(thi - tlo));
    curves.push_back(l);
    rows += "<tr><td class=\"l\" title=\"" + escape(text(PB_CORRELATION_REFERENCE)) + "\">" + escape(name) +
            "</td><td class=\"l\">" + escape(kind) + "</td><td class=\"l\">" + escape(text(PB_CORRELATION_FORMULA)) +
            "</td><td>" +
            (std::isfinite(par) ? escape(text(PB_CORRELATION_PARAMETER_NAME)) + " = " + num(par) : "\u2014") +
            "</td><td>" + num(tlo) + "</td><td>" + num(thi) + "</td><td>" + num(thi - tlo, 3) + "</td></tr>";
  }
  svg::Chart ch;
  ch.x_label = "\u03c6 [\u2013] (from the positions, as Fig. 9)";
  ch.y_label = "\u03c4 [\u2013]";
  ch.width = 900;
  ch.height = 460;
  ch.x_min = lo;
  ch.x_max = hi;
  ch.series = curves;
  ch.series.insert(ch.series.end(), points.begin(), points.end());
  // Measured change of tau over sigma, from the main set's fit.
  std::string measured;
  for (const SetFits& s : c.sets) {
    const Fit* ft = s.find("tau");
    const Fit* fp = s.find("porosity_bbox");
    if (!ft || !ft->selected() || ft->x.empty()) continue;
    const double a = min_of(ft->x), b = max_of(ft->x);
    measured += (measured.empty() ? "" : "; ") + std::string("set ") + escape(s.name) + ": \u03c4 changes by " +
                num(ft->eval(b) - ft->eval(a), 3) + " from \u03c3 = " + num(a) + " to " + num(b) + " mm" +
                (fp && fp->selected() ? " while \u03c6 changes by " + num(fp->eval(b) - fp->eval(a), 3) : "");
  }
  const std::string caption =
      "<b>Fig. 19 (paper).</b> Tortuosity \u03c4 [\u2013] against porosity \u03c6 [\u2013]: this run's beds (points; "
      "\u03c6 from the positions, \u03c4 the PTM mean), this run's fitted (\u03c6(\u03c3), \u03c4(\u03c3)) per set, "
      "the "
      "paper's Eqs. 13 and 20 as the same parametric curve, and the \u03c4(\u03c6) correlations of porebed "
      "(pb_tortuosity_correlation_eval, solid thick: geometric; others hydraulic, diffusive or electrical, "
      "\u03c4 = \u221a(\u03c4\u00b2) where the source gives \u03c4\u00b2), each over the run's \u03c6 range where it "
      "applies. " +
      (measured.empty() ? std::string() : measured + ". ") +
      "Over the run's whole \u03c6 range the correlations change by at most " + num(max_change, 3) +
      ": as in the paper, they cannot follow the \u03c3 trend." +
      (same ? ""
            : " The paper's curve lies at \u03c6 \u2248 0.411\u20130.414, outside this run's range (" + rich_html(why) +
                  ").");
  std::string out = figure("fig-tau-phi", svg::render(ch), caption, "wide");
  out +=
      "<table id=\"tab-correlations\"><caption>\u03c4(\u03c6) correlations at the smallest and largest porosity of "
      "this run's beds (\u03c6 = " +
      num(min_of(phis)) + " and " + num(max_of(phis)) +
      "); hover a name for the source.</caption><tr><th class=\"l\">correlation</th><th class=\"l\">kind</th>"
      "<th class=\"l\">published "
      "formula</th><th>constant</th><th>\u03c4(\u03c6<sub>min</sub>)</th><th>\u03c4(\u03c6<sub>max</sub>)</th>"
      "<th>\u0394\u03c4</th></tr>" +
      rows + "</table>\n";
  return out;
}

// ------------------------------------------------------------------------------------------
// Tables
// ------------------------------------------------------------------------------------------

struct RelErr {
  int n = 0;
  double mean = kNaN, max = kNaN;
  void add(double ratio) {
    if (!std::isfinite(ratio)) return;
    const double e = std::fabs(ratio - 1);
    mean = n == 0 ? e : (mean * n + e) / (n + 1);
    max = n == 0 ? e : std::max(max, e);
    ++n;
  }
};

// |f_run / f_paper - 1| over the study's sigmas.
RelErr fit_vs_paper(const Fit& f, const paper::Function& pf, const std::vector<double>& grid) {
  RelErr e;
  for (double s : grid) e.add(f.eval(s) / paper::evaluate(pf.model, pf.params, s));
  return e;
}

std::string se_text(const Model& m) {
  std::string out;
  for (std::size_t i = 0; i < m.p.size(); ++i) {
    out += (i ? "<br>" : "") + std::string("p<sub>") + std::to_string(i + 1) + "</sub> = " + num(m.p[i], 5);
    if (i < m.se.size() && std::isfinite(m.se[i])) out += " \u00b1 " + num(m.se[i], 2);
  }
  return out;
}

std::string whiteness_cell(const Model& m) {
  std::string verdict = m.whiteness.empty() ? (m.white ? "white" : "\u2014") : m.whiteness;
  std::string s = escape(verdict);
  const bool verdict_only = verdict == "exact fit" || verdict == "too few points";
  if (!verdict_only && std::isfinite(m.zeta))
    s += " (\u03b6 = " + num(m.zeta, 3) + (std::isfinite(m.zeta_crit) ? " / " + num(m.zeta_crit, 3) : "") + ")";
  return s;
}

std::string paper_attr(const std::string& key, const std::vector<double>& values) {
  std::string v;
  for (double x : values) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", x);
    v += (v.empty() ? "" : " ") + std::string(buf);
  }
  return " class=\"paper\" data-paper=\"" + escape(key) + "\" data-values=\"" + v + "\"";
}

// This run's fitted functions next to the paper's (Eqs. 11-20 or Table 3).
std::string fits_table(const Context& c, const std::vector<std::string>& quantities, const std::string& id,
                       const std::string& caption, const std::string& paper_group) {
  const std::vector<double> grid = unique_sorted(c.study.sigmas_mm);
  std::string out = "<table id=\"" + id + "\"><caption>" + caption +
                    "</caption><tr><th class=\"l\">quantity</th>"
                    "<th>set</th><th class=\"l\">this run: selected model, function of \u03c3 [mm]</th>"
                    "<th class=\"l\">parameters \u00b1 standard error</th><th class=\"l\">residuals</th>"
                    "<th class=\"l\">paper</th><th>run vs paper: mean / max |f<sub>run</sub>/f<sub>paper</sub> \u2212 "
                    "1| [%]</th></tr>";
  for (const std::string& q : quantities) {
    const QuantityInfo info = info_of(q);
    const paper::Function* pf = paper::function_for(q);
    std::string why;
    const bool same = comparable(c, q, &why);
    bool any = false;
    for (std::size_t i = 0; i < c.sets.size(); ++i) {
      const Fit* f = c.sets[i].find(q);
      if (!f) continue;
      if (any && q.rfind("direct_", 0) == 0) break;  // the direct values are the same in every set
      any = true;
      const Model* m = f->selected();
      out += "<tr><td class=\"l\">" + rich_html(info.symbol) + " [" + rich_html(info.unit) + "]" +
             (info.figure.empty() || info.figure == "Table 3"
                  ? ""
                  : " <span class=\"note\">" + escape(info.figure) + "</span>") +
             "</td><td>" + escape(c.sets[i].name) + "</td>";
      if (m)
        out += "<td class=\"l\">" + m->name + ": " + html_function(m->number, m->p) + "</td><td class=\"l params\">" +
               se_text(*m) + "</td><td class=\"l\">" + whiteness_cell(*m) + "</td>";
      else
        out += "<td class=\"l\" colspan=\"3\">no model selected" + (f->note.empty() ? "" : ": " + escape(f->note)) +
               "</td>";
      if (pf) {
        out += "<td" + paper_attr(paper_group + "." + pf->key, pf->params) + " style=\"text-align:left\">" +
               escape(pf->label) + ": " + rich_html(pf->printed) + "</td>";
        if (m && same) {
          const RelErr e = fit_vs_paper(*f, *pf, grid);
          out += "<td>" + pct(e.mean) + " / " + pct(e.max) + "</td>";
        } else {
          out += "<td class=\"note\" title=\"" + escape(why) + "\">" +
                 (m ? "not the paper's setup" : std::string("\u2014")) + "</td>";
        }
      } else {
        out += "<td class=\"l note\">" +
               std::string(q == "porosity" || q == "porosity_bbox" ? "none for set B (no model fitted, sec. 3.4)"
                                                                   : "none (not in the paper)") +
               "</td><td>\u2014</td>";
      }
      out += "</tr>";
    }
  }
  return out + "</table>\n";
}

// Table 4: indirect vs direct per bed and between the fitted functions.
std::string table4(const Context& c) {
  const std::vector<double> grid = unique_sorted(c.study.sigmas_mm);
  std::string out =
      "<table id=\"tab-table4\"><caption><b>Table 4 (paper).</b> Relative error between the indirect (packed bed) and "
      "the direct (distribution) values, |indirect/direct \u2212 1| [%]: per bed of this run (matched by \u03c3) and "
      "between the two fitted functions at the study's \u03c3 values, next to the paper's (fit functions, set "
      "A).</caption>"
      "<tr><th class=\"l\" rowspan=\"2\">quantity</th><th rowspan=\"2\">set</th><th colspan=\"3\">this run, per "
      "bed</th>"
      "<th colspan=\"2\">this run, fitted functions</th><th colspan=\"2\">paper</th></tr>"
      "<tr><th>beds</th><th>mean</th><th>max</th><th>mean</th><th>max</th><th>mean</th><th>max</th></tr>";
  for (const paper::Table4Row& row : paper::table4()) {
    const QuantityInfo info = info_of(row.quantity);
    bool first = true;
    for (const SetFits& s : c.sets) {
      const Fit* ind = s.find(row.quantity);
      const Fit* dir = s.find("direct_" + row.quantity);
      if (!ind || !dir) continue;
      RelErr bed, fit;
      for (std::size_t i = 0; i < ind->x.size(); ++i)
        for (std::size_t j = 0; j < dir->x.size(); ++j)
          if (near(ind->x[i], dir->x[j], 1e-9)) {
            bed.add(ind->y[i] / dir->y[j]);
            break;
          }
      if (ind->selected() && dir->selected())
        for (double x : grid) fit.add(ind->eval(x) / dir->eval(x));
      out += "<tr><td class=\"l\">" + rich_html(info.symbol) + "</td><td>" + escape(s.name) + "</td><td>" +
             std::to_string(bed.n) + "</td><td>" + pct3(bed.mean) + "</td><td>" + pct3(bed.max) + "</td><td>" +
             pct3(fit.mean) + "</td><td>" + pct3(fit.max) + "</td>";
      if (first)
        out += "<td" + paper_attr("table4_rel_error_pct." + row.quantity + ".mean", {row.mean_pct}) + ">" +
               fixed(row.mean_pct, 2) + "</td><td" +
               paper_attr("table4_rel_error_pct." + row.quantity + ".max", {row.max_pct}) + ">" +
               fixed(row.max_pct, 2) + "</td>";
      else
        out += "<td class=\"note\">\u2033</td><td class=\"note\">\u2033</td>";
      out += "</tr>";
      first = false;
    }
  }
  return out + "</table>\n";
}

// Porosity against phi_e (section 3.4's min/max relative errors).
std::string porosity_table(const Context& c) {
  std::string out =
      "<table id=\"tab-porosity\"><caption>Porosity of the packed beds against the target \u03c6<sub>e</sub> = " +
      num(c.study.porosity) +
      ": smallest and largest |\u03c6/\u03c6<sub>e</sub> \u2212 1| [%] over the beds (paper, sec. 3.4: "
      "\u201cDEM\u201d = container, Fig. 7; PathFinder = positions, Fig. 9).</caption><tr><th "
      "class=\"l\">porosity</th><th>set</th>"
      "<th>beds</th><th>min</th><th>max</th><th>paper min</th><th>paper max</th></tr>";
  for (const std::string q : {"porosity", "porosity_bbox"}) {
    for (const SetFits& s : c.sets) {
      const Fit* f = s.find(q);
      if (!f) continue;
      double lo = kNaN, hi = kNaN;
      int n = 0;
      for (double y : f->y) {
        const double e = std::fabs(y / c.study.porosity - 1);
        if (!std::isfinite(e)) continue;
        lo = n == 0 ? e : std::min(lo, e);
        hi = n == 0 ? e : std::max(hi, e);
        ++n;
      }
      out += "<tr><td class=\"l\">" + std::string(q == "porosity" ? "container (Fig. 7)" : "positions (Fig. 9)") +
             "</td><td>" + escape(s.name) + "</td><td>" + std::to_string(n) + "</td><td>" + pct3(lo) + "</td><td>" +
             pct3(hi) + "</td>";
      bool found = false;
      for (const paper::PorosityError& pe : paper::porosity_errors())
        if (pe.set == s.name && pe.quantity == q) {
          const std::string key =
              std::string("porosity_relative_error_pct.") + pe.set + "." + (q == "porosity" ? "dem" : "pathfinder");
          out += "<td" + paper_attr(key + ".min", {pe.min_pct}) + ">" + fixed(pe.min_pct, 2) + "</td><td" +
                 paper_attr(key + ".max", {pe.max_pct}) + ">" + fixed(pe.max_pct, 2) + "</td>";
          found = true;
        }
      if (!found) out += "<td>\u2014</td><td>\u2014</td>";
      out += "</tr>";
    }
  }
  return out + "</table>\n";
}

// Table 5 from sensitivity.csv, next to the printed values and to Eq. 23 on the paper's functions.
std::string table5(const Context& c) {
  const TextTable& t = c.sensitivity;
  const int set_col = t.require("set"), q_col = t.require("quantity"), m_col = t.require("model"),
            b_col = t.require("sigma_base_mm"), s_col = t.require("sigma_mm"), i_col = t.require("indicator");
  std::vector<double> sigmas;
  for (std::size_t r = 0; r < t.rows.size(); ++r) sigmas.push_back(t.number(r, s_col));
  sigmas = unique_sorted(sigmas);
  // Rows: (quantity, set) in the paper's order first, then the rest in file order.
  std::vector<std::pair<std::string, std::string>> keys;
  auto add_key = [&](const std::string& q, const std::string& s) {
    if (std::find(keys.begin(), keys.end(), std::make_pair(q, s)) == keys.end()) keys.emplace_back(q, s);
  };
  for (const paper::Table5Row& p : paper::table5())
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      if (t.text(r, q_col) == p.quantity) add_key(p.quantity, t.text(r, set_col));
  for (std::size_t r = 0; r < t.rows.size(); ++r) add_key(t.text(r, q_col), t.text(r, set_col));

  std::string head =
      "<tr><th class=\"l\" rowspan=\"2\">quantity</th><th rowspan=\"2\">set</th><th rowspan=\"2\">model</th>";
  std::string head2 = "<tr>";
  for (double s : sigmas) {
    const bool paper_col = std::fabs(s - 0.6) < 1e-9 || std::fabs(s - 1.15) < 1e-9;
    head += "<th colspan=\"" + std::string(paper_col ? "3" : "1") + "\">|I|<sub>" + num(s) +
            "</sub> \u00d7 10<sup>2</sup></th>";
    head2 += "<th>this run</th>" +
             std::string(paper_col ? "<th>paper (printed)</th><th>paper's functions, Eq. 23</th>" : "");
  }
  head += "</tr>";
  head2 += "</tr>";
  double base = kNaN;
  for (std::size_t r = 0; r < t.rows.size(); ++r) base = t.number(r, b_col);
  std::string out =
      "<table id=\"tab-sensitivity\"><caption><b>Table 5 (paper).</b> Normalised sensitivity indicator "
      "|I| = ((y(\u03c3) \u2212 y(\u03c3<sub>b</sub>))/y(\u03c3<sub>b</sub>)) / ((\u03c3 \u2212 "
      "\u03c3<sub>b</sub>)/\u03c3<sub>b</sub>) "
      "(Eqs. 21\u201324) of each quantity's selected model, \u03c3<sub>b</sub> = " +
      num(base) +
      " mm, shown \u00d7 10<sup>2</sup> as the paper prints it; next to it the paper's Table 5 and the "
      "indicator of the paper's own Eqs. 14\u201320 (set A).</caption>" +
      head + head2;
  for (const auto& [q, set] : keys) {
    const QuantityInfo info = info_of(q);
    std::string model;
    std::map<double, double> value;
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      if (t.text(r, q_col) == q && t.text(r, set_col) == set) {
        model = t.text(r, m_col);
        value[t.number(r, s_col)] = t.number(r, i_col);
      }
    const paper::Table5Row* pr = nullptr;
    for (const paper::Table5Row& p : paper::table5())
      if (p.quantity == q) pr = &p;
    const paper::Function* pf = paper::function_for(q);
    out += "<tr><td class=\"l\">" + rich_html(info.symbol) + (q.rfind("direct_", 0) == 0 ? " (direct)" : "") +
           "</td><td>" + escape(set) + "</td><td>" + escape(model) + "</td>";
    for (double s : sigmas) {
      double v = kNaN;
      for (const auto& [x, y] : value)
        if (near(x, s, 1e-9)) v = y;
      out += "<td>" + num(v * 100, 3) + "</td>";
      const bool at06 = std::fabs(s - 0.6) < 1e-9, at115 = std::fabs(s - 1.15) < 1e-9;
      if (!(at06 || at115)) continue;
      if (pr) {
        const double printed = at06 ? pr->at_0_6 : pr->at_1_15;
        out += "<td" + paper_attr(std::string("table5_sensitivity_x1e-2.") + q + "." + (at06 ? "0" : "1"), {printed}) +
               ">" + fixed(printed, 2) + "</td>";
      } else {
        out += "<td>\u2014</td>";
      }
      if (pf && pr) {
        const double sb = paper::kSigmaBaseMm;
        const double yb = paper::evaluate(pf->model, pf->params, sb), y = paper::evaluate(pf->model, pf->params, s);
        out += "<td>" + num(((y - yb) / yb) / ((s - sb) / sb) * 100, 3) + "</td>";
      } else {
        out += "<td>\u2014</td>";
      }
    }
    out += "</tr>";
  }
  out +=
      "</table><p class=\"note\">The paper's Table 5 has known slips (docs/method.md#paper-typos): S<sub>0,Carman</sub> "
      "at "
      "\u03c3 = 0.6 should be about \u22120.20, and the S<sub>0,Kozeny</sub> entry at 1.15 repeats Carman's. Its "
      "\u03c4 row "
      "does not follow from Eq. 20 either (compare the last column).</p>\n";
  return out;
}

// closures.csv per set.
std::string closures_table(const Context& c) {
  const TextTable& t = c.closures;
  const int set_col = t.require("set"), s_col = t.require("sigma_mm"), law_col = t.require("law"),
            a_col = t.require("A"), b_col = t.require("B");
  const int phi_col = t.find("porosity"), s0_col = t.find("S0_carman"), tau_col = t.find("tau");
  std::vector<std::string> laws;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (std::find(laws.begin(), laws.end(), t.text(r, law_col)) == laws.end()) laws.push_back(t.text(r, law_col));
  std::string out =
      "<table id=\"tab-closures\"><caption>Closures \u2212dp/dx = A\u03bcv + B\u03c1v\u00b2 (paper Eq. 1) from this "
      "run's fitted \u03c6(\u03c3) (container), S<sub>0,Carman</sub>(\u03c3) and \u03c4(\u03c3) (closures.csv; "
      "OpenFOAM DarcyForchheimer d = A, f = 2B). A in 1/m\u00b2, B in 1/m.</caption><tr><th>set</th><th>\u03c3 "
      "[mm]</th>"
      "<th>\u03c6 [\u2013]</th><th>S<sub>0,Carman</sub> [1/m]</th><th>\u03c4 [\u2013]</th>";
  for (const std::string& law : laws) out += "<th>" + escape(law) + " A</th><th>" + escape(law) + " B</th>";
  out += "</tr>";
  std::vector<std::pair<std::string, double>> keys;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto k = std::make_pair(t.text(r, set_col), t.number(r, s_col));
    bool seen = false;
    for (const auto& x : keys) seen = seen || (x.first == k.first && near(x.second, k.second, 1e-9));
    if (!seen) keys.push_back(k);
  }
  for (const auto& [set, sigma] : keys) {
    std::size_t first = t.rows.size();
    for (std::size_t r = 0; r < t.rows.size() && first == t.rows.size(); ++r)
      if (t.text(r, set_col) == set && near(t.number(r, s_col), sigma, 1e-9)) first = r;
    out += "<tr><td>" + escape(set) + "</td><td>" + num(sigma) + "</td><td>" + num(t.number(first, phi_col)) +
           "</td><td>" + num(t.number(first, s0_col)) + "</td><td>" + num(t.number(first, tau_col)) + "</td>";
    for (const std::string& law : laws) {
      double a = kNaN, b = kNaN;
      for (std::size_t r = 0; r < t.rows.size(); ++r)
        if (t.text(r, set_col) == set && near(t.number(r, s_col), sigma, 1e-9) && t.text(r, law_col) == law) {
          a = t.number(r, a_col);
          b = t.number(r, b_col);
        }
      out += "<td>" + num(a) + "</td><td>" + num(b) + "</td>";
    }
    out += "</tr>";
  }
  return out + "</table>\n";
}

// Every model of every quantity: AIC, dAIC, weight, whiteness; the selected one marked.
std::string aic_tables(const Context& c) {
  std::string out = "<div id=\"tab-aic\">";
  for (const SetFits& s : c.sets) {
    out += "<details open><summary>" + rich_html(set_label(s)) +
           ": the six models of Table 2 for every quantity</summary>"
           "<table class=\"aic\"><tr><th class=\"l\">quantity</th><th>model</th><th class=\"l\">fitted function of "
           "\u03c3 [mm]</th>"
           "<th class=\"l\">status</th><th>RSS</th><th>AIC</th><th>AICc</th><th>\u0394AIC</th><th>weight</th>"
           "<th class=\"l\">residuals (\u03b6 / \u03c7\u00b2<sub>0.95</sub>)</th></tr>";
    std::vector<std::string> order;
    for (const QuantityInfo& i : quantity_infos()) order.push_back(i.key);
    for (const QuantityInfo& i : quantity_infos()) order.push_back("direct_" + i.key);
    for (const auto& [name, f] : s.q)
      if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
    for (const std::string& q : order) {
      const Fit* f = s.find(q);
      if (!f) continue;
      const QuantityInfo info = info_of(q);
      const std::size_t n = std::max<std::size_t>(1, f->models.size());
      const std::string qcell = "<td class=\"l q\" rowspan=\"" + std::to_string(n) + "\">" + rich_html(info.symbol) +
                                " [" + rich_html(info.unit) + "]<br><span class=\"note\">" + escape(q) + ", " +
                                std::to_string(f->x.size()) + " points</span></td>";
      if (f->models.empty()) {
        out += "<tr>" + qcell + "<td colspan=\"9\" class=\"l note\">no fit" +
               (f->note.empty() ? "" : ": " + escape(f->note)) + "</td></tr>";
        continue;
      }
      for (std::size_t i = 0; i < f->models.size(); ++i) {
        const Model& m = f->models[i];
        const bool sel = m.name == f->best;
        out += std::string("<tr") + (sel ? " class=\"selected\"" : "") + ">" + (i == 0 ? qcell : "") + "<td>" +
               (sel ? "\u2605 " : "") + m.name + "</td><td class=\"l\">" +
               (m.has_params ? html_function(m.number, m.p) : escape(m.formula)) + "</td><td class=\"l\">" +
               escape(m.status) + (m.note.empty() ? "" : "<span class=\"note\">: " + escape(m.note) + "</span>") +
               "</td>";
        if (m.has_stats)
          out += "<td>" + num(m.rss, 3) + "</td><td>" + fixed(m.aic, 2) + "</td><td>" + fixed(m.aicc, 2) + "</td><td>" +
                 fixed(m.delta, 2) + "</td><td>" + fixed(m.weight, 3) + "</td><td class=\"l\">" + whiteness_cell(m) +
                 "</td>";
        else
          out += "<td colspan=\"6\">\u2014</td>";
        out += "</tr>";
      }
    }
    out += "</table></details>";
  }
  return out +
         "<p class=\"note\">\u2605 = selected by AIC (ties within \u0394AIC &lt; 2 go to fewer parameters). Residuals "
         "are \u201cwhite\u201d when \u03b6 = N\u03a3r<sub>k</sub>\u00b2 \u2264 \u03c7\u00b2<sub>0.95</sub>(M): no "
         "trend left.</p></div>\n";
}

// What the closure check (report_closure_check.cpp) needs: results.csv's rows and the fits.
closure_check::Input closure_input(const Context& c) {
  closure_check::Input in;
  for (const SetFits& s : c.sets) {
    in.sets.push_back(s.name);
    for (const auto& [name, f] : s.q)
      if (const Model* m = f.selected(); m && !f.x.empty())
        in.curves.push_back({s.name, name, m->name, m->number, m->p, min_of(f.x), max_of(f.x)});
  }
  const TextTable& t = c.results;
  const int set_col = t.require("set"), s_col = t.require("sigma_mm");
  std::vector<std::string> wanted = closure_check::columns();
  wanted.push_back("tau_mean");
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    closure_check::Row row;
    row.set = t.text(r, set_col);
    row.sigma_mm = t.number(r, s_col);
    for (const std::string& name : wanted) row.v[name] = t.number(r, name);  // NaN for a missing column
    in.rows.push_back(row);
  }
  in.permeability = c.study.permeability;
  for (const Bed& b : c.beds) {
    const std::string status = b.rec.value("pore_status", std::string());
    if (!status.empty() && status != "PB_OK")
      in.pore_failures.push_back(b.id + " (" + status + ": " + b.rec.value("pore_message", std::string()) + ")");
  }
  in.ptm_nx = c.study.ptm_nx;
  in.ptm_ny = c.study.ptm_ny;
  return in;
}

// ------------------------------------------------------------------------------------------
// Header
// ------------------------------------------------------------------------------------------

std::string seconds_text(double s) {
  if (!std::isfinite(s)) return "\u2014";
  char buf[64];
  if (s < 120)
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 7200)
    std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.2f h", s / 3600);
  return buf;
}

std::string header(const Context& c) {
  const StudyInfo& st = c.study;
  const std::size_t expected = st.sigmas_mm.size() * st.seeds.size() * st.ks.size();
  std::size_t ok = 0;
  std::vector<std::string> failed;
  double rem = 0, props = 0, ptm = 0, pore = 0, longest = 0;
  std::string longest_id;
  for (const Bed& b : c.beds) {
    if (b.status == "PB_OK")
      ++ok;
    else
      failed.push_back(b.id + " (" + b.status + (b.message.empty() ? "" : ": " + b.message) + ")");
    const json sec = b.rec.value("seconds", json::object());
    const double r = jnum_at(sec, "rem"), p = jnum_at(sec, "properties"), t = jnum_at(sec, "ptm"),
                 k = jnum_at(sec, "permeability");
    double total = 0;
    if (std::isfinite(r)) rem += r, total += r;
    if (std::isfinite(p)) props += p, total += p;
    if (std::isfinite(t)) ptm += t, total += t;
    if (std::isfinite(k)) pore += k, total += k;
    if (total > longest) longest = total, longest_id = b.id;
  }
  double paths = 0, paths_failed = 0;
  {
    const int pf = c.results.find("paths_failed");
    for (std::size_t r = 0; r < c.results.rows.size() && pf >= 0; ++r) {
      const double v = c.results.number(r, pf);
      if (std::isfinite(v)) paths_failed += v, paths += st.ptm_nx * static_cast<double>(st.ptm_ny);
    }
  }
  std::string sets;
  for (double k : st.ks) sets += (sets.empty() ? "" : ", ") + escape(set_name(k)) + ": k = " + num(k, 3);
  std::string sigmas;
  for (double s : st.sigmas_mm) sigmas += (sigmas.empty() ? "" : ", ") + num(s);
  std::string seeds;
  for (long long s : st.seeds) seeds += (seeds.empty() ? "" : ", ") + std::to_string(s);
  char when[64] = "";
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
  std::string why;
  const bool paper_setup = comparable(c, "Vs", &why);
  const double n_beds = static_cast<double>(c.beds.size());

  std::string o = "<header id=\"summary\"><h1>porebed study \u201c" + escape(st.name) + "\u201d</h1>";
  o += "<p class=\"sub\">The pipeline of Sobieski &amp; Lipi\u0144ski (2019), <i>Transport in Porous Media</i>, "
       "section 3, "
       "rerun by porebed " +
       escape(pb_version_string()) + "; report written " + escape(when) + ".</p>";
  o += "<table class=\"summary\"><tr><th class=\"l\">beds done</th><td class=\"l\"><b>" +
       std::to_string(c.beds.size()) + " of " + std::to_string(expected) + "</b> (" + std::to_string(ok) + " packed" +
       (failed.empty() ? "" : ", " + std::to_string(failed.size()) + " failed") + ")</td></tr>";
  if (!failed.empty()) {
    std::string list;
    for (const auto& f : failed) list += (list.empty() ? "" : "; ") + escape(f);
    o += "<tr><th class=\"l\">failed beds</th><td class=\"l bad\">" + list + "</td></tr>";
  }
  if (!c.not_done.empty()) {
    std::string list;
    for (std::size_t i = 0; i < c.not_done.size() && i < 30; ++i) list += (i ? ", " : "") + escape(c.not_done[i]);
    if (c.not_done.size() > 30) list += ", \u2026 (" + std::to_string(c.not_done.size()) + " in all)";
    o += "<tr><th class=\"l\">not done</th><td class=\"l bad\">" + list + "</td></tr>";
  }
  const double busy = rem + props + ptm + pore;
  o += "<tr><th class=\"l\">time in the beds (sum)</th><td class=\"l\">" + seconds_text(busy) + ": REM " +
       seconds_text(rem) + ", properties " + seconds_text(props) + ", PTM " + seconds_text(ptm) +
       ", permeability " + seconds_text(pore) + "; per bed " + seconds_text(n_beds > 0 ? busy / n_beds : kNaN) +
       " on average, longest " +
       seconds_text(longest) + " (" + escape(longest_id) + ")</td></tr>";
  if (paths > 0)
    o += "<tr><th class=\"l\">PTM paths failed</th><td class=\"l\">" + num(paths_failed, 6) + " of " + num(paths, 8) +
         " (" + pct(paths_failed / paths, 3) + " %)</td></tr>";
  o += "</table>";
  o += "<table class=\"summary\"><tr><th class=\"l\">mean diameter d<sub>e</sub></th><td class=\"l\">" +
       num(st.d_mean * 1e3) + " mm</td><th class=\"l\">target porosity \u03c6<sub>e</sub></th><td class=\"l\">" +
       num(st.porosity) +
       "</td></tr>"
       "<tr><th class=\"l\">requested particles N</th><td class=\"l\">" +
       std::to_string(st.n_particles) + "</td><th class=\"l\">fractions n<sub>f</sub></th><td class=\"l\">" +
       std::to_string(st.n_fractions) +
       "</td></tr>"
       "<tr><th class=\"l\">sets (REM expansion factor)</th><td class=\"l\">" +
       sets + "</td><th class=\"l\">seeds</th><td class=\"l\">" + seeds +
       "</td></tr><tr><th class=\"l\">\u03c3 [mm] (" + std::to_string(st.sigmas_mm.size()) +
       ")</th><td class=\"l\" colspan=\"3\">" + sigmas + "</td></tr><tr><th class=\"l\">PTM</th><td class=\"l\">" +
       std::to_string(st.ptm_nx) + " \u00d7 " + std::to_string(st.ptm_ny) + " start points, rule set " +
       escape(st.ptm_variant) + "</td><th class=\"l\">Monte Carlo samples</th><td class=\"l\">" +
       num(static_cast<double>(st.samples), 6) +
       "</td></tr>"
       "<tr><th class=\"l\">sensitivity base \u03c3<sub>b</sub></th><td class=\"l\">" +
       num(st.sigma_base_mm) + " mm</td><th class=\"l\">closure fluid</th><td class=\"l\">\u03bc = " + num(st.mu) +
       " Pa s, \u03c1 = " + num(st.rho) + " kg/m\u00b3, v = " + num(st.velocity) + " m/s</td></tr></table>";
  o += "<p class=\"" + std::string(paper_setup ? "ok" : "note") + "\">" +
       (paper_setup ? std::string("The setup is the paper's (d<sub>e</sub>, \u03c6<sub>e</sub>, N, n<sub>f</sub>): "
                                  "every published value is compared.")
                    : "Not the paper's setup (" + rich_html(why) +
                          "): volumes, surfaces and l<sub>c</sub> are not compared with the paper, only their shapes "
                          "are shown.") +
       " \u03c3 is in mm in every fitted function, as in the paper; the quantities are in SI units.</p></header>\n";
  return o;
}

const char* kCss = R"CSS(
body{font-family:"DejaVu Sans",Arial,sans-serif;color:#222;margin:0 auto;max-width:1420px;padding:0 18px 48px;line-height:1.4;background:#fafafa}
h1{font-size:1.6em;margin:18px 0 4px}h2{font-size:1.3em;border-bottom:2px solid #c8c8c8;margin-top:2.2em;padding-bottom:2px}
p.sub{margin:0 0 10px;color:#444}p.note,.note{color:#666;font-size:.88em}p.ok{color:#1a6b1a}.bad{color:#b00000}
nav ol{columns:3;font-size:.92em}
.figs{display:flex;flex-wrap:wrap;gap:16px;align-items:flex-start}
figure{margin:0;flex:1 1 560px;max-width:700px;background:#fff;border:1px solid #ddd;padding:8px}
figure.wide,figure.maps{max-width:1100px;flex-basis:900px}
figure svg.chart{width:100%;height:auto;display:block}
.pair{display:flex;flex-wrap:wrap;gap:6px}.pair svg.chart{flex:1 1 420px;width:49%}
.maps-row{display:flex;gap:8px;margin-bottom:8px}.map{flex:1 1 0;min-width:0}.maptitle{font-size:.85em;color:#333}
svg.taumap{width:100%;height:auto;display:block}
figcaption{font-size:.86em;margin-top:6px}
table{border-collapse:collapse;font-size:.84em;margin:10px 0 18px;background:#fff}
caption{caption-side:top;text-align:left;padding:4px 0;font-size:1.02em}
th,td{border:1px solid #cfcfcf;padding:2px 6px;text-align:right;vertical-align:top}
th{background:#eee}.l{text-align:left}td.paper{background:#fff6df}
tr.selected td{background:#e6f3e6;font-weight:bold}tr.selected td.q{background:#fff;font-weight:normal}
td.params{white-space:nowrap}
table.summary{font-size:.9em}details{margin:8px 0}summary{cursor:pointer;font-weight:bold}
@media print{figure,table{break-inside:avoid}body{background:#fff}}
)CSS";

std::string build_html(const Context& c) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
      "<title>porebed study " +
      escape(c.study.name) + "</title><style>" + kCss + "</style></head><body>\n";
  h += header(c);
  h += "<nav><ol><li><a href=\"#sec-psd\">Particle size distribution (Figs. 4, 6)</a></li>"
       "<li><a href=\"#sec-indirect\">Porosity, volumes, surfaces (Figs. 7\u201315)</a></li>"
       "<li><a href=\"#sec-tau\">Tortuosity (Figs. 16\u201319)</a></li>"
       "<li><a href=\"#sec-fits\">Fitted functions (Eqs. 11\u201320, Table 3)</a></li>"
       "<li><a href=\"#sec-table4\">Indirect vs direct (Table 4)</a></li>"
       "<li><a href=\"#sec-sensitivity\">Sensitivity (Table 5)</a></li>"
       "<li><a href=\"#sec-closures\">Closures</a></li><li><a href=\"#sec-closure-check\">Closure check "
       "(pore-network K)</a></li><li><a href=\"#sec-aic\">Model selection "
       "(AIC)</a></li></ol></nav>\n";

  h += "<section id=\"sec-psd\"><h2>1. Particle size distribution (paper Figs. 4 and 6)</h2><div class=\"figs\">" +
       psd_figures(c) + "</div></section>\n";

  h += "<section id=\"sec-indirect\"><h2>2. Porosity, volumes and surfaces of the packed beds (paper Figs. "
       "7\u201315)</h2>"
       "<p class=\"note\">Indirect values from the packed beds. V, V<sub>p</sub> and l<sub>c</sub> use the volume the "
       "runner assigns to the bed (see fits.json); the grey dotted line is the direct value of the requested "
       "distribution at \u03c6<sub>e</sub>.</p><div class=\"figs\">";
  const std::vector<std::pair<std::string, std::string>> figs = {{"porosity", "fig-porosity"},
                                                                 {"lc", "fig-lc"},
                                                                 {"porosity_bbox", "fig-porosity-bbox"},
                                                                 {"Vs", "fig-Vs"},
                                                                 {"Vp", "fig-Vp"},
                                                                 {"V", "fig-V"},
                                                                 {"Sp", "fig-Sp"},
                                                                 {"S0_kozeny", "fig-S0-kozeny"},
                                                                 {"S0_carman", "fig-S0-carman"}};
  for (const auto& [q, id] : figs) h += quantity_figure(c, q, id);
  h += "</div>" + porosity_table(c) + "</section>\n";

  h += "<section id=\"sec-tau\"><h2>3. Geometric tortuosity (paper Figs. 16\u201319)</h2><div class=\"figs\">";
  h += maps_figures(c);
  h += tau_figure(c, "tau", "tau_mean", "fig-tau");
  h += tau_figure(c, "tau_core", "tau_core_mean", "fig-tau-core");
  const closure_check::Input closure_data = closure_input(c);
  h += closure_check::tau_shortest_figure(closure_data);
  h += "</div>" + tau_verdict_paragraph(c) + "<div class=\"figs\">" + correlation_figure(c) + "</div></section>\n";

  h += "<section id=\"sec-fits\"><h2>4. Fitted functions (paper Eqs. 11\u201320 and Table 3)</h2>";
  h += fits_table(
      c, {"porosity", "lc", "porosity_bbox", "Vs", "Vp", "V", "Sp", "S0_kozeny", "S0_carman", "tau", "tau_core"},
      "tab-fits",
      "This run's functions of \u03c3 [mm] (model selected by AIC, per set) next to the paper's Eqs. 11\u201320 "
      "(set A, indirect). The last column compares the two functions at the study's \u03c3 values.",
      "indirect_set_A");
  h += fits_table(
      c, {"direct_Vs", "direct_Vp", "direct_V", "direct_lc", "direct_Sp", "direct_S0_carman", "direct_S0_kozeny"},
      "tab-direct",
      "<b>Table 3 (paper).</b> Direct (analytical) values of the requested distribution at \u03c6<sub>e</sub>, "
      "fitted against \u03c3 [mm] (one set shown: they do not depend on k), next to the paper's \u201chat\u201d "
      "functions. "
      "The paper chose its forms by hand (docs/method.md#fitting: AIC picks the cubic for l<sub>c</sub> and "
      "S<sub>0</sub>).",
      "table3_direct");
  h += "</section>\n";
  h += "<section id=\"sec-table4\"><h2>5. Indirect against direct (paper Table 4)</h2>" + table4(c) + "</section>\n";
  h += "<section id=\"sec-sensitivity\"><h2>6. Sensitivity (paper Table 5)</h2>" + table5(c) + "</section>\n";
  h += "<section id=\"sec-closures\"><h2>7. Closures for CFD</h2>" + closures_table(c) + "</section>\n";
  h += closure_check::section(closure_data, "8. Closure check: pore-network permeability against the closures");
  h += "<section id=\"sec-aic\"><h2>9. Model selection: every model of Table 2 for every quantity</h2>" +
       aic_tables(c) + "</section>\n";
  h += "<footer><p class=\"note\">Files of this study (next to this report): study.json, results.csv, fits.json, "
       "sensitivity.csv, closures.csv, model.json (the fitted functions for solvers at run time, docs/runtime.md), "
       "beds/&lt;id&gt;/{bed.csv, tau.csv, tau.svg, record.json}. Paper values as "
       "printed "
       "(tests/data/paper-published.json); known slips: \u03c4 = 1.208 at \u03c3 = 0 in the text while Eq. 20 gives "
       "1.214, "
       "Table 5 (see there). This file is self-contained: no scripts, no network.</p></footer>\n</body></html>\n";
  return h;
}

std::vector<Bed> read_beds(const std::string& dir, const StudyInfo& st, std::vector<std::string>& not_done) {
  const std::string beds_dir = dir + "/beds";
  std::error_code ec;
  if (!fs::is_directory(beds_dir, ec)) fail(beds_dir + ": missing (no bed folders)");
  std::map<std::string, Bed> found;
  std::vector<std::string> without_record;
  for (const auto& entry : fs::directory_iterator(beds_dir, ec)) {
    if (!entry.is_directory()) continue;
    const std::string bdir = entry.path().string();
    const std::string rpath = bdir + "/record.json";
    if (!fs::exists(rpath)) {
      without_record.push_back(entry.path().filename().string());
      continue;
    }
    Bed b;
    b.dir = bdir;
    b.rec = read_json(rpath);
    if (!b.rec.is_object()) fail(rpath + ": not a JSON object");
    for (const char* key : {"id", "set", "sigma", "seed", "status"})
      if (!b.rec.contains(key)) fail(rpath + ": no key \"" + key + "\" (docs/study.md)");
    if (!b.rec["id"].is_string() || !b.rec["set"].is_string() || !b.rec["status"].is_string())
      fail(rpath + ": id, set and status must be strings");
    b.id = b.rec["id"].get<std::string>();
    b.set = b.rec["set"].get<std::string>();
    b.status = b.rec["status"].get<std::string>();
    b.sigma_mm = jnum(b.rec["sigma"], rpath + ": sigma") * 1e3;
    b.k = b.rec.contains("k") ? jnum(b.rec["k"], rpath + ": k") : kNaN;
    if (!b.rec["seed"].is_number_integer()) fail(rpath + ": seed must be a whole number");
    b.seed = b.rec["seed"].get<long long>();
    if (b.rec.contains("message") && b.rec["message"].is_string()) b.message = b.rec["message"].get<std::string>();
    found[b.id] = b;
  }
  if (ec) fail(beds_dir + ": " + ec.message());
  std::vector<Bed> beds;
  std::set<std::string> expected;
  for (const BedSpec& spec : st.beds) {
    const std::string& id = spec.id;
    expected.insert(id);
    const auto it = found.find(id);
    if (it == found.end()) {
      not_done.push_back(id);
    } else {
      beds.push_back(it->second);
      found.erase(it);
    }
  }
  for (auto& [id, b] : found) beds.push_back(b);  // beds of another description: shown, not counted as expected
  for (const std::string& id : without_record)
    if (!expected.count(id) && std::find(not_done.begin(), not_done.end(), id) == not_done.end())
      not_done.push_back(id);
  return beds;
}

}  // namespace

void write_study_report(const std::string& out_dir) {
  Context c;
  c.dir = out_dir;
  c.study = read_study(out_dir + "/study.json");
  c.beds = read_beds(out_dir, c.study, c.not_done);
  c.results = read_table(out_dir + "/results.csv",
                         {"id", "set", "seed", "sigma_mm", "tau_mean", "tau_core_mean", "porosity_bbox"});
  c.sets = read_fits(out_dir + "/fits.json", c.study);
  c.sensitivity =
      read_table(out_dir + "/sensitivity.csv", {"set", "quantity", "model", "sigma_base_mm", "sigma_mm", "indicator"});
  c.closures = read_table(out_dir + "/closures.csv", {"set", "sigma_mm", "law", "A", "B"});
  const std::string html = build_html(c);
  pb::write_file_atomically(out_dir + "/report.html", [&](std::FILE* f) {
    if (std::fwrite(html.data(), 1, html.size(), f) != html.size())
      throw std::runtime_error(out_dir + "/report.html: write failed");
  });
}

}  // namespace pb::cli
