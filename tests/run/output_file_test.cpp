// Output files are written whole or reported as failed, with the system's reason.
#include "polyform/run/output_file.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "support/scenario.hpp"

namespace polyform {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return {};
}

TEST(OutputFile, WritesWholeFiles) {
  const auto dir = testing::temp_dir("output-file");
  std::string big(3'000'000, 'x');  // larger than the buffer
  {
    OutputFile f(dir / "a.txt");
    f.write("head\n");
    f.write(big);
    f.write("tail\n");
    f.close();
    f.close();  // idempotent
  }
  EXPECT_EQ(testing::read_file(dir / "a.txt"), "head\n" + big + "tail\n");
  write_file(dir / "b.json", "{}\n");
  EXPECT_EQ(testing::read_file(dir / "b.json"), "{}\n");
}

// The full-disk case of metrics.json: a small file whose every byte fits the stream's buffer.
// The old writer checked the stream before flushing it and reported success.
TEST(OutputFile, AFullDiskIsAnErrorWithItsReason) {
  const std::string small = error_of([] { write_file("/dev/full", "{\"polygon_error_final\": 0.01}\n"); });
  EXPECT_NE(small.find("/dev/full"), std::string::npos) << small;
  EXPECT_NE(small.find("No space left on device"), std::string::npos) << small;
  const std::string streamed = error_of([] {
    OutputFile f("/dev/full");
    for (int i = 0; i < 100; ++i) f.write(std::string(100'000, 'y'));
    f.close();
  });
  EXPECT_NE(streamed.find("No space left on device"), std::string::npos) << streamed;
}

TEST(OutputFile, AFolderThatCannotBeWrittenIsNamed) {
  const std::string e = error_of([] { OutputFile f("/nonexistent-folder/x.csv"); });
  EXPECT_NE(e.find("cannot create /nonexistent-folder/x.csv: No such file or directory"), std::string::npos) << e;
}

}  // namespace
}  // namespace polyform
