#include "polyform/view/run_view.hpp"

#include "polyform/view/bundle.hpp"
#include "polyform/view/page.hpp"
#include "polyform/view/run_data.hpp"

namespace polyform::view {

std::uintmax_t write_run_view(const std::filesystem::path& dir) {
  const nlohmann::json data = run_data(dir);
  const std::string html =
      page_html(data["name"].get<std::string>() + " - polyform view", run_script(), run_style(), data);
  write_page(dir / kViewFile, html);
  return html.size();
}

}  // namespace polyform::view
