#include "polyform/view/sweep_view.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "polyform/view/bundle.hpp"
#include "polyform/view/page.hpp"
#include "polyform/view/run_data.hpp"
#include "polyform/view/run_view.hpp"
#include "polyform/view/view_error.hpp"

namespace polyform::view {
namespace fs = std::filesystem;
namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ViewError("cannot read " + path.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The run ids of summary.csv: its first column (run ids are plain words, never quoted).
std::vector<std::string> run_ids(const std::string& csv) {
  std::vector<std::string> ids;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  if (line.rfind("run_id", 0) != 0) throw ViewError("summary.csv does not start with the column run_id");
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    ids.push_back(line.substr(0, line.find(',')));
  }
  return ids;
}

}  // namespace

bool is_sweep_dir(const fs::path& dir) {
  return fs::is_regular_file(dir / "summary.csv") && fs::is_directory(dir / "runs");
}

SweepViewResult write_sweep_view(const fs::path& dir) {
  if (!is_sweep_dir(dir)) throw ViewError(dir.string() + " is not a sweep's folder (it needs summary.csv and runs/)");
  const std::string csv = read_text(dir / "summary.csv");
  SweepViewResult r;
  nlohmann::json links = nlohmann::json::object();
  for (const std::string& id : run_ids(csv)) {
    ++r.runs;
    const fs::path run = dir / "runs" / id;
    const std::string link = "runs/" + id + "/" + kViewFile;
    if (fs::is_regular_file(run / kViewFile)) {
      ++r.pages_present;
      links[id] = link;
    } else if (is_run_dir(run)) {
      (void)write_run_view(run);
      ++r.pages_written;
      links[id] = link;
    } else {
      ++r.without_outputs;
      links[id] = nullptr;
    }
  }
  nlohmann::json data;
  data["kind"] = "sweep";
  fs::path named = fs::absolute(dir).lexically_normal();
  if (named.filename().empty()) named = named.parent_path();  // "sweep/" is the folder sweep
  data["name"] = named.filename().string();
  data["summary_csv"] = csv;
  data["links"] = std::move(links);
  write_page(dir / kViewFile, page_html(data["name"].get<std::string>() + " - polyform sweep view", sweep_script(),
                                        sweep_style(), data));
  return r;
}

}  // namespace polyform::view
