// VCD writer (declaration-ordered, deterministic) and a reader for the diff.
#include "skinsim/traces/vcd.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <functional>

#include "record_batch.h"
#include "skinsim/core/error.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/gzip.h"
#include "skinsim/traces/number_format.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

namespace {
// VCD identifiers and names: printable, no white space.
bool is_vcd_name(std::string_view s) {
  if (s.empty()) return false;
  for (unsigned char c : s) {
    if (c <= ' ' || c >= 127 || c == '.' || c == '$' || c == '[' || c == ']') return false;
  }
  return true;
}

std::vector<std::string> split_scope(std::string_view scope) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= scope.size() && !scope.empty()) {
    const std::size_t p = scope.find('.', start);
    parts.emplace_back(
        scope.substr(start, p == std::string_view::npos ? std::string_view::npos : p - start));
    if (p == std::string_view::npos) break;
    start = p + 1;
  }
  return parts;
}

// One value line (with '\n') of a variable `id`; `bits` is the value, or a real's double.
void append_value_line(std::string& out, std::string_view id, int width, bool real,
                       std::uint64_t bits) {
  if (real) {
    double v = 0;
    std::memcpy(&v, &bits, sizeof v);
    out += 'r';
    append_double(out, v);
    out += ' ';
  } else if (width == 1) {
    out += bits ? '1' : '0';
  } else {
    out += 'b';
    for (int b = width - 1; b >= 0; --b) out += ((bits >> b) & 1u) ? '1' : '0';
    out += ' ';
  }
  out += id;
  out += '\n';
}

std::uint64_t real_bits(double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

// Ends an instant's changes in the binary records (no signal has this index).
constexpr std::uint32_t kEndOfInstant = 0xffffffffu;
}  // namespace

// The text's state on the writer thread: only its jobs touch it.
struct VcdWriter::Formatter {
  struct Var {
    std::string id;
    int width = 1;
    bool real = false;
  };
  std::vector<Var> vars;  // by signal index
  std::int64_t last_written_time_ns = 0;
  std::string stamp, text;
};

std::string VcdWriter::id_code(std::size_t i) {
  // Base-94 over '!'..'~', shortest codes first.
  std::string s;
  do {
    s += static_cast<char>('!' + i % 94);
    i /= 94;
  } while (i-- > 0);
  return s;
}

VcdWriter::VcdWriter(const fs::path& file, std::string top_scope, FileOptions options)
    : file_(std::make_unique<AtomicFile>(file, options)), top_(std::move(top_scope)) {
  if (!is_vcd_name(top_)) throw skinsim::InputError("bad VCD top scope '" + top_ + "'");
  // With a writer thread the value lines are made there, from binary records.
  if (options.writer) {
    writer_ = options.writer;
    formatter_ = std::make_unique<Formatter>();
    records_.reserve(detail::kRecordBatchBytes + 4096);
  }
}

VcdWriter::~VcdWriter() {
  if (writer_) writer_->drain();  // its jobs use formatter_ and file_
}

VcdSignal VcdWriter::declare(std::string_view scope, std::string_view name, int width) {
  if (header_written_)
    throw skinsim::InputError("VCD signal " + std::string(name) +
                              " declared after the first change");
  if (!is_vcd_name(name))
    throw skinsim::InputError("bad VCD signal name '" + std::string(name) + "'");
  for (const auto& part : split_scope(scope)) {
    if (!is_vcd_name(part)) throw skinsim::InputError("bad VCD scope '" + std::string(scope) + "'");
  }
  if (width < 1 || width > 64)
    throw skinsim::InputError("VCD width must be 1..64 for " + std::string(name));
  for (const auto& s : signals_) {
    if (s.scope == scope && s.name == name)
      throw skinsim::InputError("duplicate VCD signal " + std::string(name));
  }
  Signal s{.scope = std::string(scope),
           .name = std::string(name),
           .id = id_code(signals_.size()),
           .width = width};
  signals_.push_back(std::move(s));
  pending_bits_.resize((signals_.size() + 63) / 64, 0);
  return VcdSignal{signals_.size() - 1};
}

VcdSignal VcdWriter::add_signal(std::string_view scope, std::string_view name, int width,
                                std::uint64_t initial) {
  if (width >= 1 && width < 64 && (initial >> width) != 0)
    throw skinsim::InputError("initial value does not fit " + std::string(name));
  const VcdSignal sig = declare(scope, name, width);
  signals_[sig.index].value = initial;
  return sig;
}

VcdSignal VcdWriter::add_real(std::string_view scope, std::string_view name, double initial) {
  if (!std::isfinite(initial))
    throw skinsim::InputError("initial value of " + std::string(name) + " is not finite");
  const VcdSignal sig = declare(scope, name, 64);
  signals_[sig.index].real = true;
  signals_[sig.index].real_value = initial;
  return sig;
}

std::string VcdWriter::value_text(const Signal& s, std::uint64_t v) const {
  if (s.real) return "r" + format_double(s.real_value) + " " + s.id;
  if (s.width == 1) return (v ? "1" : "0") + s.id;
  std::string bits = "b";
  for (int b = s.width - 1; b >= 0; --b) bits += ((v >> b) & 1u) ? '1' : '0';
  return bits + " " + s.id;
}

void VcdWriter::append_value(std::string& out, const Signal& s) const {
  append_value_line(out, s.id, s.width, s.real, s.real ? real_bits(s.real_value) : s.value);
}

void VcdWriter::write_header() {
  std::string h = "$version skinsim $end\n$timescale 1 ns $end\n";
  h += "$scope module " + top_ + " $end\n";
  // Scope tree in order of first declaration; signals in declaration order within a scope.
  struct Node {
    std::string name;
    std::vector<std::size_t> signals;
    std::vector<std::unique_ptr<Node>> children;
  };
  Node root;
  for (std::size_t i = 0; i < signals_.size(); ++i) {
    Node* n = &root;
    for (const auto& part : split_scope(signals_[i].scope)) {
      Node* next = nullptr;
      for (auto& c : n->children) {
        if (c->name == part) next = c.get();
      }
      if (!next) {
        n->children.push_back(std::make_unique<Node>());
        n->children.back()->name = part;
        next = n->children.back().get();
      }
      n = next;
    }
    n->signals.push_back(i);
  }
  header_position_.assign(signals_.size(), 0);
  std::size_t position = 0;
  std::function<void(const Node&, const std::string&)> emit = [&](const Node& n,
                                                                  const std::string& path) {
    for (std::size_t i : n.signals) {
      const Signal& s = signals_[i];
      header_position_[i] = position++;
      if (listener_) listener_->vcd_variable(path + s.name, s.width, s.real);
      h += std::string(s.real ? "$var real " : "$var wire ") + std::to_string(s.width) + " " +
           s.id + " " + s.name;
      if (s.width > 1 && !s.real) h += " [" + std::to_string(s.width - 1) + ":0]";
      h += " $end\n";
    }
    for (const auto& c : n.children) {
      h += "$scope module " + c->name + " $end\n";
      emit(*c, path + c->name + ".");
      h += "$upscope $end\n";
    }
  };
  emit(root, "");
  h += "$upscope $end\n$enddefinitions $end\n#0\n$dumpvars\n";
  for (std::size_t i = 0; i < signals_.size(); ++i) {
    const Signal& s = signals_[i];
    h += value_text(s, s.value) + "\n";
    if (listener_ && !s.real) listener_->vcd_value(header_position_[i], 0, s.value);
  }
  h += "$end\n";
  file_->write(h);
  header_written_ = true;
  if (formatter_) {
    for (const Signal& s : signals_) formatter_->vars.push_back({s.id, s.width, s.real});
  }
}

void VcdWriter::flush_pending() {
  if (!any_pending_) return;
  any_pending_ = false;
  out_.clear();
  const std::size_t mark = records_.size();
  if (writer_) detail::put_raw(records_, current_time_ns_);
  bool any = false;
  // Declaration order within the instant: the pending bits from the lowest index up.
  for (std::size_t w = 0; w < pending_bits_.size(); ++w) {
    for (std::uint64_t bits = pending_bits_[w]; bits != 0; bits &= bits - 1) {
      const std::size_t i = w * 64 + static_cast<std::size_t>(std::countr_zero(bits));
      Signal& s = signals_[i];
      if (s.real) {  // bitwise: -0 and 0 differ, a NaN never reaches here
        if (std::memcmp(&s.real_pending, &s.real_value, sizeof(double)) == 0) continue;
        s.real_value = s.real_pending;
      } else {
        if (s.pending == s.value) continue;
        s.value = s.pending;
        if (listener_) listener_->vcd_value(header_position_[i], current_time_ns_, s.value);
      }
      any = true;
      if (writer_) {
        detail::put_raw(records_, static_cast<std::uint32_t>(i));
        detail::put_raw(records_, s.real ? real_bits(s.real_value) : s.value);
      } else {
        append_value(out_, s);
      }
    }
    pending_bits_[w] = 0;
  }
  if (!any) {
    records_.resize(mark);
    return;
  }
  const bool stamp = current_time_ns_ != last_written_time_ns_;
  last_written_time_ns_ = current_time_ns_;
  if (writer_) {
    detail::put_raw(records_, kEndOfInstant);
    if (records_.size() >= detail::kRecordBatchBytes) post_changes();
    return;
  }
  if (stamp) {
    std::string text = "#";
    append_int(text, current_time_ns_);
    text += '\n';
    file_->write(text);
  }
  file_->write(out_);
}

void VcdWriter::post_changes() {
  detail::post_records(
      *writer_, *file_, records_, [f = formatter_.get(), file = file_.get()](std::string_view in) {
        while (!in.empty()) {
          const auto t = detail::get_raw<std::int64_t>(in);
          if (t != f->last_written_time_ns) {  // the same two writes as without the thread
            f->stamp = "#";
            append_int(f->stamp, t);
            f->stamp += '\n';
            file->write_on_writer(f->stamp);
            f->last_written_time_ns = t;
          }
          f->text.clear();
          for (auto i = detail::get_raw<std::uint32_t>(in); i != kEndOfInstant;
               i = detail::get_raw<std::uint32_t>(in)) {
            const Formatter::Var& v = f->vars[i];
            append_value_line(f->text, v.id, v.width, v.real, detail::get_raw<std::uint64_t>(in));
          }
          file->write_on_writer(f->text);
        }
      });
}

VcdWriter::Signal& VcdWriter::at_time(SimTime t, VcdSignal sig) {
  if (!file_) throw skinsim::InputError("VCD already finished");
  if (sig.index >= signals_.size()) throw skinsim::InputError("unknown VCD signal");
  Signal& s = signals_[sig.index];
  if (t.count_ns() < 0) throw skinsim::InputError("negative VCD time");
  if (!header_written_) write_header();
  if (t.count_ns() < current_time_ns_) {
    throw skinsim::InputError("VCD change of " + s.name + " at " + std::to_string(t.count_ns()) +
                              " ns is before " + std::to_string(current_time_ns_) + " ns");
  }
  if (t.count_ns() > current_time_ns_) {
    flush_pending();
    current_time_ns_ = t.count_ns();
  }
  return s;
}

void VcdWriter::change(SimTime t, VcdSignal sig, std::uint64_t value) {
  if (sig.index < signals_.size()) {
    const Signal& s = signals_[sig.index];
    if (s.real) throw skinsim::InputError("VCD signal " + s.name + " is real: use change_real");
    if (s.width < 64 && (value >> s.width) != 0) {
      throw skinsim::InputError("value " + std::to_string(value) + " does not fit " +
                                std::to_string(s.width) + "-bit VCD signal " + s.name);
    }
  }
  Signal& s = at_time(t, sig);
  s.pending = value;
  pending_bits_[sig.index / 64] |= std::uint64_t{1} << (sig.index % 64);
  any_pending_ = true;
}

void VcdWriter::change_real(SimTime t, VcdSignal sig, double value) {
  if (sig.index < signals_.size()) {
    const Signal& s = signals_[sig.index];
    if (!s.real) throw skinsim::InputError("VCD signal " + s.name + " is not real");
    if (!std::isfinite(value))
      throw skinsim::InputError("VCD value of " + s.name + " is not finite");
  }
  Signal& s = at_time(t, sig);
  s.real_pending = value;
  pending_bits_[sig.index / 64] |= std::uint64_t{1} << (sig.index % 64);
  any_pending_ = true;
}

void VcdWriter::finish(SimTime end) {
  if (!file_) return;
  if (!header_written_) write_header();
  if (end.count_ns() < current_time_ns_)
    throw skinsim::InputError("VCD end time before the last change");
  flush_pending();
  if (writer_) {
    post_changes();
    writer_->drain();  // every line in the file's buffer before the last one and commit()
  }
  if (end.count_ns() > last_written_time_ns_) file_->write("#" + format_int(end.count_ns()) + "\n");
  file_->commit();
  file_.reset();
}

// ---------------------------------------------------------------------------- reader

namespace {
struct Token {
  std::string_view text;
  std::size_t line = 1, col = 1;
};

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> tokens;
  std::size_t line = 1, col = 1, i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      col = 1;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      ++col;
      ++i;
    } else {
      const std::size_t start = i, start_col = col;
      while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r' &&
             text[i] != '\n') {
        ++i;
        ++col;
      }
      tokens.push_back({text.substr(start, i - start), line, start_col});
    }
  }
  return tokens;
}

// Extends binary digits to `width` as VCD does: with x/z if the leftmost digit is one.
std::string extend(std::string_view digits, int width) {
  std::string s(digits);
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (static_cast<int>(s.size()) >= width)
    return s.substr(s.size() - static_cast<std::size_t>(width));
  const char fill = (!s.empty() && (s[0] == 'x' || s[0] == 'z')) ? s[0] : '0';
  return std::string(static_cast<std::size_t>(width) - s.size(), fill) + s;
}
}  // namespace

VcdTrace parse_vcd(std::string_view text, const std::string& origin) {
  const auto tokens = tokenize(text);
  auto error = [&](const Token& t, const std::string& msg) {
    return skinsim::InputError(origin + ":" + std::to_string(t.line) + ":" + std::to_string(t.col) +
                               ": " + msg);
  };
  VcdTrace trace;
  std::map<std::string, std::vector<std::string>, std::less<>> by_id;  // id -> full names
  std::vector<std::string> scope;
  bool definitions_done = false;
  std::int64_t now = 0;
  bool seen_time = false;
  std::size_t i = 0;
  // Collects tokens up to the matching $end.
  auto until_end = [&](const Token& start) {
    std::vector<Token> body;
    while (true) {
      if (++i >= tokens.size()) throw error(start, "missing $end after " + std::string(start.text));
      if (tokens[i].text == "$end") return body;
      body.push_back(tokens[i]);
    }
  };
  auto record = [&](const Token& at, std::string_view id, std::string value) {
    const auto it = by_id.find(id);
    if (it == by_id.end()) throw error(at, "unknown identifier '" + std::string(id) + "'");
    if (!definitions_done) throw error(at, "value change before $enddefinitions");
    for (const auto& name : it->second) {
      auto& var = trace.vars[name];
      const std::string v = var.real ? value : extend(value, var.width);
      auto& ch = var.changes;
      if (!ch.empty() && ch.back().first == now)
        ch.back().second = v;
      else
        ch.emplace_back(now, v);
    }
  };
  for (; i < tokens.size(); ++i) {
    const Token& t = tokens[i];
    const std::string_view s = t.text;
    if (s == "$scope") {
      const auto body = until_end(t);
      if (body.size() != 2) throw error(t, "$scope needs a type and a name");
      scope.emplace_back(body[1].text);
    } else if (s == "$upscope") {
      if (!until_end(t).empty()) throw error(t, "$upscope takes no arguments");
      if (scope.empty()) throw error(t, "$upscope without $scope");
      scope.pop_back();
    } else if (s == "$var") {
      const auto body = until_end(t);
      if (body.size() != 4 && body.size() != 5)
        throw error(t, "$var needs type, width, id, name [range]");
      std::int64_t width = 0;
      if (!parse_int(body[1].text, width) || width < 1) throw error(body[1], "bad $var width");
      std::string full;
      for (const auto& sc : scope) full += sc + ".";
      full += std::string(body[3].text);
      if (trace.vars.count(full)) throw error(body[3], "duplicate variable " + full);
      trace.vars[full].width = static_cast<int>(width);
      trace.vars[full].real = body[0].text == "real";
      by_id[std::string(body[2].text)].push_back(full);
    } else if (s == "$timescale") {
      const auto body = until_end(t);
      std::string ts;
      for (const auto& b : body) ts += std::string(b.text);
      if (ts != "1ns") throw error(t, "only $timescale 1 ns is supported, found '" + ts + "'");
    } else if (s == "$enddefinitions") {
      until_end(t);
      if (!scope.empty()) throw error(t, "$enddefinitions inside a $scope");
      definitions_done = true;
    } else if (s == "$comment" || s == "$date" || s == "$version") {
      until_end(t);
    } else if (s == "$dumpvars" || s == "$dumpall" || s == "$dumpon" || s == "$dumpoff" ||
               s == "$end") {
      // Value changes inside these blocks are read like any other; the $end is skipped.
    } else if (s[0] == '#') {
      std::int64_t tn = 0;
      if (!parse_int(s.substr(1), tn) || tn < 0) throw error(t, "bad timestamp");
      if (seen_time && tn < now) throw error(t, "timestamp goes backwards");
      now = tn;
      seen_time = true;
      trace.end_time_ns = now;
    } else if (s[0] == 'b' || s[0] == 'B') {
      if (i + 1 >= tokens.size()) throw error(t, "vector value without identifier");
      const std::string_view digits = s.substr(1);
      if (digits.empty() || digits.find_first_not_of("01xXzZ") != std::string_view::npos)
        throw error(t, "bad vector value");
      record(t, tokens[++i].text, std::string(digits));
    } else if (s[0] == 'r' || s[0] == 'R') {
      if (i + 1 >= tokens.size()) throw error(t, "real value without identifier");
      double v = 0;
      if (!parse_double(s.substr(1), v)) throw error(t, "bad real value");
      record(t, tokens[++i].text, std::string(s.substr(1)));
    } else if (std::string_view("01xXzZ").find(s[0]) != std::string_view::npos) {
      if (s.size() < 2) throw error(t, "scalar value without identifier");
      record(t, s.substr(1), std::string(1, s[0]));
    } else {
      throw error(t, "unexpected '" + std::string(s) + "'");
    }
  }
  if (!definitions_done) throw skinsim::InputError(origin + ": no $enddefinitions");
  return trace;
}

VcdTrace read_vcd(const fs::path& file) { return parse_vcd(read_trace_text(file), file.string()); }

}  // namespace skinsim::traces
