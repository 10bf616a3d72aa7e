// gnuplot batch runner: a valid script makes a real PNG/SVG, a broken one throws with
// gnuplot's own message.
#include "skinsim/traces/gnuplot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "skinsim/traces/atomic_file.h"
#include "test_util.h"

namespace tr = skinsim::traces;

TEST(Gnuplot, QuoteDoublesSingleQuotes) {
  EXPECT_EQ(tr::gnuplot_quote("a'b"), "'a''b'");
  EXPECT_EQ(tr::gnuplot_quote(""), "''");
}

TEST(Gnuplot, DatablockHasHeaderRowsAndBlankLineForEmptyRow) {
  const std::string b = tr::gnuplot_datablock("d", {"x", "y"}, {{0.1, 2}, {}, {3, -4.5}});
  EXPECT_EQ(b, "$d << EOD\n# x y\n0.1 2\n\n3 -4.5\nEOD\n");
}

TEST(Gnuplot, PngAndSvgAreWritten) {
  if (!tr::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const auto dir = tr::testing::scratch_dir();
  tr::write_gnuplot_data(dir / "line.dat", {"x", "y"}, {{0, 0}, {1, 1}, {2, 4}});
  std::string png = tr::gnuplot_terminal(tr::PlotFormat::kPng, 320, 240, "line.png");
  png += "plot 'line.dat' using 1:2 with lines title 'y'\n";
  tr::run_gnuplot(dir, "line_png.gp", png);
  const std::string bytes = tr::read_file(dir / "line.png");
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));  // PNG signature

  std::string svg = tr::gnuplot_terminal(tr::PlotFormat::kSvg, 320, 240, "line.svg");
  svg += tr::gnuplot_datablock("d", {"x", "y"}, {{0, 1}, {1, 0}});
  svg += "plot $d using 1:2 with lines notitle\n";
  tr::run_gnuplot(dir, "line_svg.gp", svg);
  EXPECT_NE(tr::read_file(dir / "line.svg").find("<svg"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "line_svg.gp.stderr"));
}

TEST(Gnuplot, FailureCarriesGnuplotMessage) {
  if (!tr::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const auto dir = tr::testing::scratch_dir();
  try {
    tr::run_gnuplot(dir, "bad.gp", "plot 'no_such_file.dat' using 1:2\n");
    FAIL() << "expected GnuplotError";
  } catch (const tr::GnuplotError& e) {
    EXPECT_NE(e.stderr_text().find("no_such_file.dat"), std::string::npos) << e.stderr_text();
    EXPECT_NE(std::string(e.what()).find("bad.gp"), std::string::npos);
  }
}

namespace {
// The files of `dir` (names, sorted) and the bytes of `name`.
std::vector<std::string> names_in(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// A script with a warning on stderr: one of its two data files is missing.
std::string png_script(const std::string& file) {
  return tr::gnuplot_terminal(tr::PlotFormat::kPng, 320, 240, file) +
         "set title 'started ahead'\nplot 'line.dat' using 1:2 with lines, 'missing.dat'\n";
}
}  // namespace

TEST(GnuplotProcess, DrawsWhatRunGnuplotDrawsWithTheSameWarnings) {
  if (!tr::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const auto dir = tr::testing::scratch_dir();  // one folder: the messages name it
  tr::write_gnuplot_data(dir / "line.dat", {"x", "y"}, {{0, 0}, {1, 1}, {2, 4}});
  const std::string warnings = tr::run_gnuplot(dir, "plot.gp", png_script("plot.png"));
  const auto files = names_in(dir);
  const std::string png = tr::read_file(dir / "plot.png"), gp = tr::read_file(dir / "plot.gp");
  std::filesystem::remove(dir / "plot.png");
  std::filesystem::remove(dir / "plot.gp");
  std::string ahead;
  {
    tr::GnuplotProcess p(dir, "plot.gp");
    ahead = p.run(png_script("plot.png"));
  }
  EXPECT_EQ(ahead, warnings);
  EXPECT_NE(warnings.find("missing.dat"), std::string::npos) << warnings;
  EXPECT_EQ(names_in(dir), files);  // no fifo, no stderr file left
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "plot.gp"));
  EXPECT_TRUE(tr::read_file(dir / "plot.png") == png);
  EXPECT_EQ(tr::read_file(dir / "plot.gp"), gp);
}

TEST(GnuplotProcess, FailureIsRunGnuplotsFailure) {
  if (!tr::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const auto dir = tr::testing::scratch_dir();
  const std::string bad = "set title 'x'\nplot 'no_such_file.dat' using 1:2\nprint 'not reached'\n";
  std::string what, text;
  try {
    tr::run_gnuplot(dir, "bad.gp", bad);
    FAIL() << "expected GnuplotError";
  } catch (const tr::GnuplotError& e) {
    what = e.what();
    text = e.stderr_text();
  }
  std::filesystem::remove(dir / "bad.gp");
  tr::GnuplotProcess p(dir, "bad.gp");
  try {
    p.run(bad);
    FAIL() << "expected GnuplotError";
  } catch (const tr::GnuplotError& e) {
    EXPECT_EQ(std::string(e.what()), what);
    EXPECT_EQ(e.stderr_text(), text);
  }
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"bad.gp"});
}

TEST(GnuplotProcess, NeverRunLeavesNothing) {
  if (!tr::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const auto dir = tr::testing::scratch_dir();
  { tr::GnuplotProcess p(dir, "unused.gp"); }
  EXPECT_TRUE(names_in(dir).empty());
}
