// CSV signal traces: streaming writer and strict reader.
#include "skinsim/traces/signal_trace.h"

#include <cmath>

#include "record_batch.h"
#include "skinsim/core/error.h"
#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/gzip.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/traces/text_lines.h"

namespace skinsim::traces {
namespace fs = std::filesystem;

namespace {
constexpr std::string_view kMagic = "# skinsim signal trace v1";
constexpr std::string_view kTypesPrefix = "# types: ";

// A name or text cell may not contain separators, quotes, comment marks or white space.
bool is_token(std::string_view s) {
  if (s.empty()) return false;
  for (unsigned char c : s) {
    if (c <= ' ' || c == ',' || c == '"' || c == '#' || c == 127) return false;
  }
  return true;
}

bool parse_type(std::string_view s, ColumnType& t) {
  if (s == "int")
    t = ColumnType::kInt;
  else if (s == "real")
    t = ColumnType::kReal;
  else if (s == "text")
    t = ColumnType::kText;
  else
    return false;
  return true;
}

// Checks the column list the writer and the reader both require.
void check_columns(const std::vector<ColumnSpec>& columns, const std::string& where) {
  if (columns.empty()) throw skinsim::InputError(where + ": a trace needs at least a time column");
  const auto& t = columns[0];
  const bool ok = (t.name == "time_ns" && t.type == ColumnType::kInt) ||
                  (t.name == "time_s" && t.type == ColumnType::kReal);
  if (!ok) {
    throw skinsim::InputError(where +
                              ": first column must be time_ns (int) or time_s (real), not " +
                              t.name + " (" + std::string(column_type_name(t.type)) + ")");
  }
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (!is_token(columns[i].name)) {
      throw skinsim::InputError(where + ": bad column name '" + columns[i].name + "'");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (columns[j].name == columns[i].name) {
        throw skinsim::InputError(where + ": duplicate column " + columns[i].name);
      }
    }
  }
}

std::string header_text(const std::vector<ColumnSpec>& columns) {
  std::string s(kMagic);
  s += '\n';
  s += kTypesPrefix;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) s += ',';
    s += column_type_name(columns[i].type);
  }
  s += '\n';
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) s += ',';
    s += columns[i].name;
  }
  s += '\n';
  return s;
}
}  // namespace

std::string_view column_type_name(ColumnType t) {
  switch (t) {
    case ColumnType::kInt:
      return "int";
    case ColumnType::kReal:
      return "real";
    case ColumnType::kText:
      return "text";
  }
  return "?";
}

// The lines' state on the writer thread: only its jobs touch it.
struct SignalTraceWriter::Formatter {
  std::vector<ColumnType> types;
  std::string line;
};

SignalTraceWriter::SignalTraceWriter(const fs::path& file, std::vector<ColumnSpec> columns,
                                     FileOptions options)
    : columns_(std::move(columns)) {
  check_columns(columns_, file.string());
  file_ = std::make_unique<AtomicFile>(file, options);
  file_->write(header_text(columns_));
  // With a writer thread the rows are formatted there, from binary records.
  if (options.writer) {
    writer_ = options.writer;
    formatter_ = std::make_unique<Formatter>();
    for (const auto& c : columns_) formatter_->types.push_back(c.type);
    records_.reserve(detail::kRecordBatchBytes + 4096);
  }
}

SignalTraceWriter::~SignalTraceWriter() {
  if (writer_) writer_->drain();  // its jobs use formatter_ and file_
}

void SignalTraceWriter::begin_cell(ColumnType t) {
  if (!file_) throw skinsim::InputError("signal trace already finished");
  if (cell_ >= columns_.size()) {
    throw skinsim::InputError(file_->target().string() + ": too many cells in row " +
                              std::to_string(rows_ + 1));
  }
  if (columns_[cell_].type != t) {
    throw skinsim::InputError(file_->target().string() + ": column " + columns_[cell_].name +
                              " is " + std::string(column_type_name(columns_[cell_].type)) +
                              ", got " + std::string(column_type_name(t)));
  }
  if (cell_ > 0 && !writer_) line_ += ',';
}

SignalTraceWriter& SignalTraceWriter::add_int(std::int64_t v) {
  begin_cell(ColumnType::kInt);
  if (cell_ == 0) {
    if (has_time_ && static_cast<double>(v) < last_time_) {
      throw skinsim::InputError(file_->target().string() + ": time went backwards at row " +
                                std::to_string(rows_ + 1));
    }
    last_time_ = static_cast<double>(v);
    has_time_ = true;
  }
  if (writer_)
    detail::put_raw(records_, v);
  else
    append_int(line_, v);
  ++cell_;
  return *this;
}

SignalTraceWriter& SignalTraceWriter::add_real(double v) {
  begin_cell(ColumnType::kReal);
  if (cell_ == 0) {
    if (!std::isfinite(v) || (has_time_ && v < last_time_)) {
      throw skinsim::InputError(file_->target().string() + ": bad or decreasing time at row " +
                                std::to_string(rows_ + 1));
    }
    last_time_ = v;
    has_time_ = true;
  }
  if (writer_)
    detail::put_raw(records_, v);
  else
    append_double(line_, v);
  ++cell_;
  return *this;
}

SignalTraceWriter& SignalTraceWriter::add_text(std::string_view v) {
  begin_cell(ColumnType::kText);
  if (!is_token(v)) {
    throw skinsim::InputError(file_->target().string() + ": text cell '" + std::string(v) +
                              "' must be non-empty without ',', '\"', '#' or spaces");
  }
  if (writer_)
    detail::put_text(records_, v);
  else
    line_ += v;
  ++cell_;
  return *this;
}

void SignalTraceWriter::end_row() {
  if (!file_) throw skinsim::InputError("signal trace already finished");
  if (cell_ != columns_.size()) {
    throw skinsim::InputError(file_->target().string() + ": row " + std::to_string(rows_ + 1) +
                              " has " + std::to_string(cell_) + " of " +
                              std::to_string(columns_.size()) + " cells");
  }
  cell_ = 0;
  ++rows_;
  if (writer_) {
    if (records_.size() >= detail::kRecordBatchBytes) post_rows();
    return;
  }
  line_ += '\n';
  file_->write(line_);
  line_.clear();
}

void SignalTraceWriter::post_rows() {
  detail::post_records(
      *writer_, *file_, records_, [f = formatter_.get(), file = file_.get()](std::string_view in) {
        std::string& l = f->line;
        while (!in.empty()) {
          l.clear();
          for (std::size_t c = 0; c < f->types.size(); ++c) {
            if (c) l += ',';
            switch (f->types[c]) {
              case ColumnType::kInt:
                append_int(l, detail::get_raw<std::int64_t>(in));
                break;
              case ColumnType::kReal:
                append_double(l, detail::get_raw<double>(in));
                break;
              case ColumnType::kText:
                l += detail::get_text(in);
                break;
            }
          }
          l += '\n';
          file->write_on_writer(l);  // the same chunks as write() of the same lines
        }
      });
}

void SignalTraceWriter::finish() {
  if (!file_) return;
  if (cell_ != 0) throw skinsim::InputError(file_->target().string() + ": unfinished row");
  if (writer_) {
    post_rows();
    writer_->drain();  // every line in the file's buffer before commit() reads it
  }
  file_->commit();
  file_.reset();
}

std::size_t SignalColumn::size() const {
  switch (type) {
    case ColumnType::kInt:
      return ints.size();
    case ColumnType::kReal:
      return reals.size();
    case ColumnType::kText:
      return texts.size();
  }
  return 0;
}

double SignalColumn::number(std::size_t i) const {
  if (type == ColumnType::kInt) return static_cast<double>(ints[i]);
  if (type == ColumnType::kReal) return reals[i];
  throw skinsim::InputError("column " + name + " is text, not a number");
}

std::string SignalColumn::text(std::size_t i) const {
  if (type == ColumnType::kInt) return format_int(ints[i]);
  if (type == ColumnType::kReal) return format_double(reals[i]);
  return texts[i];
}

double SignalTrace::time_s(std::size_t i) const {
  const SignalColumn& t = columns[0];
  return t.type == ColumnType::kInt ? static_cast<double>(t.ints[i]) * 1e-9 : t.reals[i];
}

int SignalTrace::find(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

SignalTrace parse_signal_trace(std::string_view text, const std::string& origin) {
  LineReader lines(text, origin);
  std::vector<ColumnType> types;
  bool types_declared = false;
  std::string_view line;
  // Comment lines before the header; "# types:" declares the column types.
  while (true) {
    if (!lines.next(line)) throw lines.error(1, "no header line");
    if (line.empty() || line[0] != '#') break;
    if (line.substr(0, kTypesPrefix.size()) == kTypesPrefix) {
      const auto fields = split(line.substr(kTypesPrefix.size()), ',');
      std::size_t col = kTypesPrefix.size() + 1;
      for (const auto& f : fields) {
        ColumnType t;
        if (!parse_type(f, t))
          throw lines.error(col, "unknown column type '" + std::string(f) + "'");
        types.push_back(t);
        col += f.size() + 1;
      }
      types_declared = true;
    }
  }
  const std::size_t header_line = lines.line_number();
  const auto names = split(line, ',');
  if (types_declared && types.size() != names.size()) {
    throw lines.error(1, "header has " + std::to_string(names.size()) + " columns, types line " +
                             std::to_string(types.size()));
  }
  // Cells as text first; typed afterwards (types may have to be inferred).
  std::vector<std::vector<std::string_view>> cells(names.size());
  std::vector<std::vector<std::size_t>> cell_cols(names.size());
  std::vector<std::size_t> row_lines;
  while (lines.next(line)) {
    if (line.empty() && lines.at_end()) break;
    const auto fields = split(line, ',');
    if (fields.size() != names.size()) {
      throw lines.error(1, "row has " + std::to_string(fields.size()) + " cells, header " +
                               std::to_string(names.size()));
    }
    std::size_t col = 1;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      cells[c].push_back(fields[c]);
      cell_cols[c].push_back(col);
      col += fields[c].size() + 1;
    }
    row_lines.push_back(lines.line_number());
  }
  if (!types_declared) {
    for (const auto& col : cells) {
      ColumnType t = ColumnType::kInt;
      for (auto v : col) {
        std::int64_t i;
        double d;
        if (t == ColumnType::kInt && !parse_int(v, i)) t = ColumnType::kReal;
        if (t == ColumnType::kReal && !parse_double(v, d)) {
          t = ColumnType::kText;
          break;
        }
      }
      types.push_back(t);
    }
    // A time_s column of whole seconds still is a real time.
    if (!names.empty() && names[0] == "time_s" && types[0] == ColumnType::kInt)
      types[0] = ColumnType::kReal;
  }
  std::vector<ColumnSpec> specs;
  for (std::size_t c = 0; c < names.size(); ++c) specs.push_back({std::string(names[c]), types[c]});
  check_columns(specs, origin + ":" + std::to_string(header_line) + ":1");
  SignalTrace trace;
  trace.types_declared = types_declared;
  for (std::size_t c = 0; c < names.size(); ++c) {
    SignalColumn col{.name = specs[c].name, .type = specs[c].type};
    for (std::size_t r = 0; r < cells[c].size(); ++r) {
      const auto v = cells[c][r];
      auto where = [&] {
        return origin + ":" + std::to_string(row_lines[r]) + ":" + std::to_string(cell_cols[c][r]);
      };
      if (col.type == ColumnType::kInt) {
        std::int64_t i;
        if (!parse_int(v, i))
          throw skinsim::InputError(where() + ": '" + std::string(v) +
                                    "' is not an integer (column " + col.name + ")");
        col.ints.push_back(i);
      } else if (col.type == ColumnType::kReal) {
        double d;
        if (!parse_double(v, d))
          throw skinsim::InputError(where() + ": '" + std::string(v) +
                                    "' is not a number (column " + col.name + ")");
        col.reals.push_back(d);
      } else {
        if (!is_token(v))
          throw skinsim::InputError(where() + ": empty or malformed text cell (column " + col.name +
                                    ")");
        col.texts.emplace_back(v);
      }
      if (c == 0 && r > 0 && col.number(r) < col.number(r - 1)) {
        throw skinsim::InputError(where() + ": time goes backwards");
      }
      if (c == 0 && col.type == ColumnType::kReal && !std::isfinite(col.reals[r])) {
        throw skinsim::InputError(where() + ": time is not finite");
      }
    }
    trace.columns.push_back(std::move(col));
  }
  return trace;
}

SignalTrace read_signal_trace(const fs::path& file) {
  return parse_signal_trace(read_trace_text(file), file.string());
}

std::string format_signal_trace(const SignalTrace& trace) {
  std::vector<ColumnSpec> specs;
  for (const auto& c : trace.columns) specs.push_back({c.name, c.type});
  std::string s = header_text(specs);
  for (std::size_t r = 0; r < trace.rows(); ++r) {
    for (std::size_t c = 0; c < trace.columns.size(); ++c) {
      if (c) s += ',';
      const auto& col = trace.columns[c];
      if (col.type == ColumnType::kReal)
        append_double(s, col.reals[r]);
      else
        s += col.text(r);
    }
    s += '\n';
  }
  return s;
}

}  // namespace skinsim::traces
