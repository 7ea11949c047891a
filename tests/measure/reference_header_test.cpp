// A reference file's '#' header: joined with one space between words,
// numbers with thousands commas, and a clear error naming the file and
// what it does not state.
#include "measure/reference_header.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

TEST(ReferenceHeader, JoinsTheCommentLinesAndSkipsTheData) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "flotsam_reference_header.txt";
  std::ofstream(path) << "# DualSPHysics 2 threads:   15,880 steps,\n#\t205.5 s\n0.00 1.0\n# peak RSS 10 MB\n";
  const std::string header = flotsam::reference_header(path.string());
  EXPECT_EQ(header, " DualSPHysics 2 threads: 15,880 steps, 205.5 s peak RSS 10 MB ");
  const std::smatch m = flotsam::header_match(header, R"(([0-9,]+) steps, ([0-9.]+) s)", "the run", path.string());
  EXPECT_EQ(flotsam::header_number(m[1]), 15880.0);
  EXPECT_EQ(std::stod(m[2]), 205.5);
  std::filesystem::remove(path);
}

TEST(ReferenceHeader, NamesTheFileAndWhatIsMissing) {
  try {
    flotsam::header_match(" no figures here ", R"(peak RSS ([0-9.]+) MB)", "the peak RSS", "ref.txt");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "ref.txt: the header does not state the peak RSS");
  }
  EXPECT_THROW(flotsam::reference_header("/nonexistent/ref.txt"), std::runtime_error);
}

}  // namespace
