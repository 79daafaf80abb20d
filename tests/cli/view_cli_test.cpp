// `polyform view` and `polyform run`'s view.html as a user meets them: what is written, exit codes
// and messages for folders it cannot show, --serve on 127.0.0.1.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "support/scenario.hpp"
#include "support/shell.hpp"

namespace polyform {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ViewCli, RunWritesTheReplayPageUnlessNoView) {
  const auto dir = testing::temp_dir("view-run");
  auto r = testing::run_polyform("run --model point-mass --duration 2 --no-render --quiet --out a", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string html = read_text(dir / "a" / "view.html");
  EXPECT_NE(html.find("<script id=\"polyform-data\" type=\"application/json\">"), std::string::npos);
  EXPECT_NE(html.find("polyformView"), std::string::npos);  // the bundle is inline
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);    // nothing fetched
  r = testing::run_polyform("run --model point-mass --duration 2 --no-render --quiet --no-view --out b", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "b" / "view.html"));
  // polyform view writes it afterwards, the same page
  r = testing::run_polyform("view b", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote b/view.html"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "b" / "view.html"));
}

TEST(ViewCli, FoldersItCannotShowAreBadInputAndNothingIsWritten) {
  const auto dir = testing::temp_dir("view-bad");
  fs::create_directories(dir / "empty");
  // a run whose timeseries.csv was emptied, and one whose experiment is not one
  ASSERT_EQ(
      testing::run_polyform("run --model point-mass --duration 1 --no-render --no-view --quiet --out half", dir).code,
      0);
  std::ofstream(dir / "half" / "timeseries.csv") << "";
  fs::create_directories(dir / "bad");
  for (const char* f : {"trajectory.csv", "timeseries.csv"}) fs::copy_file(dir / "half" / f, dir / "bad" / f);
  std::ofstream(dir / "bad" / "config.resolved.json") << "{\"robots\": 3}";
  struct Case {
    std::string args;
    std::string message;
  };
  for (const Case& c :
       {Case{"view missing", "missing: no such folder"}, Case{"view empty", "is neither a run's output folder"},
        Case{"view half", "timeseries.csv is empty"}, Case{"view bad", "bad input: bad/config.resolved.json: /robots"},
        Case{"view", "view expects a run's or a sweep's folder"}, Case{"view empty --bogus", "unknown option --bogus"},
        Case{"view empty --serve 70000", "--serve expects a port from 0 to 65535"},
        Case{"view empty --serve x", "--serve expects a port from 0 to 65535"}}) {
    const auto r = testing::run_polyform(c.args, dir);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "empty" / "view.html"));
  EXPECT_FALSE(fs::exists(dir / "half" / "view.html"));
  EXPECT_FALSE(fs::exists(dir / "bad" / "view.html"));
  const auto help = testing::run_polyform("view --help", dir);
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("--serve [PORT]"), std::string::npos);
}

TEST(ViewCli, ServeAnswersOnLoopbackAndABusyPortIsBadInput) {
  const auto dir = testing::temp_dir("view-serve");
  ASSERT_EQ(testing::run_polyform("run --model point-mass --duration 1 --no-render --quiet --out a", dir).code, 0);
  // A server on a free port in the background; its first line says where.
  const std::string log = (dir / "serve.log").string();
  ASSERT_EQ(std::system(("cd '" + dir.string() + "' && ('" + std::string(POLYFORM_BINARY) + "' view a --serve 0 > '" +
                         log + "' 2>&1 & echo $! > serve.pid)")
                            .c_str()),
            0);
  std::string first;
  for (int i = 0; i < 100 && first.find("http://127.0.0.1:") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    first = read_text(log);
  }
  const std::string pid = read_text(dir / "serve.pid");
  const auto at = first.find("http://127.0.0.1:");
  ASSERT_NE(at, std::string::npos) << first;
  const std::string port = first.substr(at + 17, first.find('/', at + 17) - at - 17);
  // HTTP by hand (bash's /dev/tcp): the page, a 404, nothing outside the folder
  auto get = [&](const std::string& path) {
    return testing::run_shell("bash -c 'exec 3<>/dev/tcp/127.0.0.1/" + port + "; printf \"GET " + path +
                              " HTTP/1.0\\r\\n\\r\\n\" >&3; head -c 200 <&3'")
        .output;
  };
  EXPECT_NE(get("/view.html").find("HTTP/1.0 200 OK"), std::string::npos);
  EXPECT_NE(get("/").find("text/html"), std::string::npos);
  EXPECT_NE(get("/nothing.html").find("404"), std::string::npos);
  EXPECT_NE(get("/../serve.log").find("404"), std::string::npos);
  // the port it holds is busy for a second server: exit 2
  const auto busy = testing::run_polyform("view a --serve " + port, dir);
  EXPECT_EQ(busy.code, 2) << busy.output;
  EXPECT_NE(busy.output.find("cannot listen on 127.0.0.1:" + port), std::string::npos) << busy.output;
  // SIGTERM: started with `&` from sh, the server has SIGINT ignored, and keeps it so (as `run`
  // and `sweep` do); either signal stops it the same way.
  ASSERT_EQ(std::system(("kill -TERM " + pid).c_str()), 0);
  for (int i = 0; i < 60 && read_text(log).find("stopped") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_NE(read_text(log).find("stopped"), std::string::npos) << read_text(log);
}

}  // namespace
}  // namespace polyform
