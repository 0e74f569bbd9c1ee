#include "preview/player_page.hpp"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "preview/base64.hpp"
#include "preview/embedded_assets.hpp"
#include "preview/row_colours.hpp"
#include "preview/side_view.hpp"

namespace emotionize {

namespace {

using nlohmann::ordered_json;

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
    case '<': out += "&lt;"; break;
    case '>': out += "&gt;"; break;
    case '&': out += "&amp;"; break;
    case '"': out += "&quot;"; break;
    default: out += c;
    }
  }
  return out;
}

std::string megabytes(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return text;
}

ordered_json vector(const glm::vec3& v) {
  return ordered_json::array({v.x, v.y, v.z});
}

std::string detailOf(const PreviewRow& row) {
  if (!row.change || !row.change->effector_speed_ratio) {
    return row.change ? "" : "source";
  }
  char text[64];
  std::snprintf(text, sizeof text, "effector speed \xC3\x97%.2f",
                *row.change->effector_speed_ratio);
  return text;
}

ordered_json rowData(const PreviewRow& row, int index) {
  ordered_json out;
  out["name"] = row.name;
  out["colour"] = cssColour(rowColour(row.name, index));
  out["detail"] = detailOf(row);
  const int hips = row.mapping.joint(Role::hips);
  out["hips"] = hips >= 0 ? ordered_json(row.clip.skeleton.names[hips]) : ordered_json(nullptr);
  const auto seconds = [&](int frame) { return frame / row.clip.fps; };
  ordered_json periods = ordered_json::array();
  for (const Period& p : row.segmentation.periods) {
    const char* category = p.category == PeriodCategory::outgoing   ? "outgoing"
                           : p.category == PeriodCategory::incoming ? "incoming"
                                                                    : "hold";
    periods.push_back({{"start_s", seconds(p.start_frame)},
                       {"end_s", seconds(p.end_frame)},
                       {"category", category}});
  }
  out["periods"] = std::move(periods);
  ordered_json contacts = ordered_json::array();
  for (const FootContact& c : row.segmentation.contacts) {
    contacts.push_back({{"side", c.side == Side::left ? "left" : "right"},
                        {"start_s", seconds(c.start_frame)},
                        {"end_s", seconds(c.end_frame)}});
  }
  out["contacts"] = std::move(contacts);
  out["gltf"] = base64Encode(row.gltf);
  return out;
}

// JSON inside a <script> element: "</" would end the element, so it is written "<\/" (the
// same string to a JSON parser).
std::string scriptSafeJson(const ordered_json& data) {
  const std::string text = data.dump();
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += '\\';
    }
  }
  return out;
}

} // namespace

Result<std::string> buildPlayerPage(const PreviewInput& input) {
  if (input.rows.empty()) {
    return Error{input.input_name, "nothing to preview"};
  }
  std::size_t total = 0;
  for (const PreviewRow& row : input.rows) {
    total += row.gltf.size();
  }
  if (total > kMaxPlayerGltfBytes) {
    return Error{input.input_name,
                 "the player page is not written: its " + std::to_string(input.rows.size()) +
                     " glTF files take " + megabytes(total) + ", above the player's limit of " +
                     megabytes(kMaxPlayerGltfBytes) +
                     " (the filmstrip picture is written; open the outputs in a glTF viewer)"};
  }
  const PreviewRow& source = input.rows.front();
  ordered_json data;
  data["input"] = input.input_name;
  data["clip"] = source.clip.name;
  data["height_m"] = source.mapping.frame.height_m;
  data["floor_m"] = floorHeight(source.clip, source.mapping);
  data["forward"] = vector(source.mapping.frame.forward);
  data["right"] = vector(source.mapping.frame.right);
  ordered_json rows = ordered_json::array();
  for (size_t r = 0; r < input.rows.size(); ++r) {
    rows.push_back(rowData(input.rows[r], static_cast<int>(r)));
  }
  data["rows"] = std::move(rows);

  const std::string title = escapeHtml(input.input_name + " \xE2\x80\x94 " + source.clip.name);
  std::string page = "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<title>emotionize preview: " +
                     title + "</title>\n<style>\n" + std::string(embeddedAsset("player.css")) +
                     "</style>\n</head>\n<body data-state=\"loading\">\n<header><h1>" + title +
                     "</h1><p id=\"status\">Loading\xE2\x80\xA6</p></header>\n"
                     "<div id=\"stage\"><div class=\"labels\" id=\"labels\"></div></div>\n"
                     "<div id=\"controls\"><button id=\"play\" type=\"button\">Pause</button>"
                     "<input id=\"scrub\" type=\"range\" min=\"0\" max=\"1\" step=\"0.001\" "
                     "value=\"0\" aria-label=\"time\"><span id=\"clock\"></span>"
                     "<label>speed <select id=\"speed\"><option>0.25</option><option>0.5</option>"
                     "<option selected>1</option><option>2</option></select></label>"
                     "<label><input id=\"loop\" type=\"checkbox\" checked> loop</label>"
                     "<label><input id=\"follow\" type=\"checkbox\" checked> follow</label></div>\n"
                     "<canvas id=\"timeline\"></canvas>\n"
                     "<div class=\"legend\">periods:<i style=\"background:#cce0f5\"></i>outgoing"
                     "<i style=\"background:#f5dbcc\"></i>incoming<i style=\"background:#dbdbdb\">"
                     "</i>hold &nbsp; planted feet:<i style=\"background:#1a808c\"></i>left"
                     "<i style=\"background:#b8542b\"></i>right &nbsp; Each row keeps its own "
                     "timing and holds its last pose until the longest ends.</div>\n";
  page += "<script type=\"application/json\" id=\"preview-data\">" + scriptSafeJson(data) +
          "</script>\n";
  for (const EmbeddedAsset& asset : embeddedAssets()) {
    if (asset.name.ends_with(".js") && asset.name != "player.js") {
      page += "<script type=\"text/plain\" id=\"module:" + std::string(asset.name) + "\">" +
              std::string(asset.text) + "</script>\n";
    }
  }
  page += "<!-- three.js, embedded above, is distributed under this licence:\n" +
          std::string(embeddedAsset("three.LICENSE")) + "-->\n";
  page += "<script>\n" + std::string(embeddedAsset("player.js")) + "</script>\n</body>\n</html>\n";
  return page;
}

} // namespace emotionize
