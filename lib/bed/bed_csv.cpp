#include "bed/bed_csv.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

#include "util/atomic_file.h"
#include "util/check.h"
#include "util/error.h"
#include "util/number_text.h"

namespace pb {
namespace {

constexpr const char* kColumns[4] = {"x", "y", "z", "r"};

void put(std::FILE* file, const std::string& text) { std::fwrite(text.data(), 1, text.size(), file); }

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Shows a bad line or field in an error message without flooding it (a binary file has no "line").
std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 60;
  std::string out = "'";
  for (char c : s.substr(0, kMax)) out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  return out + (s.size() > kMax ? "...'" : "'");
}

// Reads one line at a time with its number, so that every error can say "<path>:<line>:".
class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "rb")) {
    if (!file_) throw Error(ErrorKind::Io, "cannot open '" + path + "': " + std::strerror(errno));
  }
  ~LineReader() {
    std::fclose(file_);
    std::free(buffer_);
  }
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // The next line without its "\n" or "\r\n", or false at the end of the file.
  bool next(std::string_view& line) {
    errno = 0;
    const ssize_t length = ::getline(&buffer_, &capacity_, file_);
    if (length < 0) {
      if (std::ferror(file_))
        throw Error(ErrorKind::Io, "cannot read '" + path_ + "': " + std::strerror(errno ? errno : EIO));
      return false;
    }
    ++number_;
    line = std::string_view(buffer_, static_cast<std::size_t>(length));
    if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    // Spreadsheets save UTF-8 CSV with a byte-order mark; it is not part of the header.
    if (number_ == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    return true;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(ErrorKind::Parse, path_ + ":" + std::to_string(number_) + ": " + message);
  }
  std::size_t number() const { return number_; }

 private:
  std::string path_;
  std::FILE* file_;
  char* buffer_ = nullptr;
  std::size_t capacity_ = 0;
  std::size_t number_ = 0;
};

bool is_header(std::string_view line) {
  std::string compact;
  for (char c : line)
    if (!std::isspace(static_cast<unsigned char>(c))) compact += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return compact == "x,y,z,r";
}

// Splits on `separator` (',' for data, any run of spaces for the container line).
std::vector<std::string_view> split(std::string_view line, char separator) {
  std::vector<std::string_view> fields;
  if (separator == ' ') {
    std::size_t i = 0;
    while (true) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i == line.size()) return fields;
      std::size_t j = i;
      while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
      fields.push_back(line.substr(i, j - i));
      i = j;
    }
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(separator, start);
    fields.push_back(trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

double finite_number(const LineReader& in, std::string_view text, const std::string& name) {
  if (text.empty()) in.fail(name + " is empty");
  double value = 0;
  switch (parse_number(text, value)) {
    case NumberParse::NotANumber: in.fail(name + " = " + quoted(text) + " is not a number");
    case NumberParse::OutOfRange: in.fail(name + " = " + quoted(text) + " is beyond the range of a double");
    case NumberParse::Ok: break;
  }
  if (!std::isfinite(value)) in.fail(name + " = " + quoted(text) + " is not a finite number");
  return value;
}

// "# container lx ly lz periodic_x periodic_y"; any other comment is free text.
bool parse_container(const LineReader& in, std::string_view comment, Container& box) {
  const auto words = split(comment, ' ');
  if (words.empty() || words[0] != "container") return false;
  if (words.size() != 6)
    in.fail("the container line has " + std::to_string(words.size() - 1) +
            " values; it must be '# container lx ly lz periodic_x periodic_y'");
  double* sizes[3] = {&box.lx, &box.ly, &box.lz};
  const char* names[3] = {"container lx", "container ly", "container lz"};
  for (int a = 0; a < 3; ++a) {
    *sizes[a] = finite_number(in, words[1 + a], names[a]);
    if (!(*sizes[a] > 0)) in.fail(std::string(names[a]) + " = " + format_number(*sizes[a]) + " is out of range; it must be > 0 (metres)");
  }
  bool* flags[2] = {&box.periodic_x, &box.periodic_y};
  for (int a = 0; a < 2; ++a) {
    if (words[4 + a] != "0" && words[4 + a] != "1")
      in.fail(std::string("container periodic_") + "xy"[a] + " = " + quoted(words[4 + a]) + " must be 0 or 1");
    *flags[a] = words[4 + a] == "1";
  }
  return true;
}

// The bounding box of the sphere surfaces becomes the container (PathFinder's volume, DESIGN.md
// section 5); the spheres move with it because a Container starts at the origin. `where` is
// "<path>:<line>: " for the error when that box is no container: a side that rounds to 0 (one
// sphere far smaller than its coordinates) or overflows a double.
void infer_container(Bed& bed, BedCsvInfo& info, const std::string& where) {
  std::vector<double>* coordinates[3] = {&bed.x, &bed.y, &bed.z};
  double* sizes[3] = {&bed.box.lx, &bed.box.ly, &bed.box.lz};
  double* origins[3] = {&info.origin_x, &info.origin_y, &info.origin_z};
  for (int a = 0; a < 3; ++a) {
    std::vector<double>& c = *coordinates[a];
    double lo = c[0] - bed.r[0], hi = c[0] + bed.r[0];
    for (std::size_t i = 1; i < c.size(); ++i) {
      lo = std::min(lo, c[i] - bed.r[i]);
      hi = std::max(hi, c[i] + bed.r[i]);
    }
    const double size = hi - lo;
    if (!(std::isfinite(size) && size > 0))
      throw Error(ErrorKind::Parse, where + "the bounding box of the spheres, the container of a file without a "
                                            "'# container' line, is " + format_number(size) + " m along " + "xyz"[a] +
                                            " (from " + format_number(lo) + " to " + format_number(hi) +
                                            "); it must be finite and > 0");
    for (double& v : c) v -= lo;
    *sizes[a] = size;
    *origins[a] = lo;
  }
  bed.box.periodic_x = bed.box.periodic_y = false;
  info.container_inferred = true;
}

}  // namespace

void write_bed_csv(const Bed& bed, const std::string& path) {
  validate_bed(bed, false);
  write_file_atomically(path, [&](std::FILE* file) {
    std::string text = "# porebed bed v1\n# container ";
    for (double l : {bed.box.lx, bed.box.ly, bed.box.lz}) {
      append_number(text, l);
      text += ' ';
    }
    text += bed.box.periodic_x ? "1 " : "0 ";
    text += bed.box.periodic_y ? "1\nx,y,z,r\n" : "0\nx,y,z,r\n";
    put(file, text);
    for (std::size_t i = 0; i < bed.size(); ++i) {
      text.clear();
      for (double v : {bed.x[i], bed.y[i], bed.z[i]}) {
        append_number(text, v);
        text += ',';
      }
      append_number(text, bed.r[i]);
      text += '\n';
      put(file, text);
    }
  });
}

Bed read_bed_csv(const std::string& path, BedCsvInfo* info_out) {
  LineReader in(path);
  Bed bed;
  BedCsvInfo info;
  bool has_container = false, has_header = false, has_content = false;
  std::string_view line;
  while (in.next(line)) {
    const std::string_view text = trim(line);
    if (text.empty()) continue;
    has_content = true;
    if (text.front() == '#') {
      Container box;
      if (parse_container(in, text.substr(1), box)) {
        if (has_container) in.fail("a second container line; the file must have at most one");
        bed.box = box;
        has_container = true;
      }
      continue;
    }
    if (!has_header) {
      if (!is_header(text)) in.fail("expected the header 'x,y,z,r', found " + quoted(text));
      has_header = true;
      continue;
    }
    const auto fields = split(text, ',');
    if (fields.size() != 4)
      in.fail("expected 4 fields (x,y,z,r), found " + std::to_string(fields.size()));
    double v[4];
    for (int k = 0; k < 4; ++k) v[k] = finite_number(in, fields[k], kColumns[k]);
    if (!(v[3] > 0)) in.fail("r = " + format_number(v[3]) + " is out of range; it must be > 0 (metres)");
    bed.x.push_back(v[0]);
    bed.y.push_back(v[1]);
    bed.z.push_back(v[2]);
    bed.r.push_back(v[3]);
  }
  const std::size_t last = std::max<std::size_t>(in.number(), 1);
  const std::string where = path + ":" + std::to_string(last) + ": ";
  if (!has_content) throw Error(ErrorKind::Parse, where + "the file is empty; expected the header 'x,y,z,r'");
  if (!has_header) throw Error(ErrorKind::Parse, where + "no header 'x,y,z,r' before the end of the file");
  if (!has_container) {
    if (bed.size() == 0)
      throw Error(ErrorKind::Parse, where + "no spheres and no '# container' line, so there is no container");
    infer_container(bed, info, where);
  }
  if (info_out) *info_out = info;
  return bed;
}

}  // namespace pb
