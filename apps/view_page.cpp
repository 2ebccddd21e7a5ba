// The page of a replay (view_replay.hpp): its data as JSON, put with the viewer's HTML, CSS and script (compiled into
// the command from web/viewer at build time: viewer_assets.hpp) into one self-contained file.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "heeltoe/core/error.hpp"
#include "view_replay.hpp"
#include "viewer_assets.hpp"

namespace heeltoe::cli {

namespace {

class Json {
 public:
  std::string out;

  void number(double x) {
    if (!std::isfinite(x)) {
      out += "null";
      return;
    }
    char digits[32];
    const auto r = std::to_chars(digits, digits + sizeof digits, x);
    out.append(digits, r.ptr);
  }
  // A string, safe inside a <script> element: '<', '>' and '&' as \u escapes, control characters escaped.
  void text(const std::string& s) {
    out += '"';
    for (unsigned char c : s) {
      switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
          if (c < 0x20 || c == '<' || c == '>' || c == '&') {
            char u[8];
            std::snprintf(u, sizeof u, "\\u%04x", c);
            out += u;
          } else {
            out += static_cast<char>(c);
          }
      }
    }
    out += '"';
  }
  void key(const char* k) {
    comma();
    text(k);
    out += ':';
    fresh_ = true;
  }
  void open(char c) {
    comma();
    out += c;
    fresh_ = true;
  }
  void close(char c) {
    out += c;
    fresh_ = false;
  }
  void value(double x) {
    comma();
    number(x);
  }
  void value(const std::string& s) {
    comma();
    text(s);
  }
  void vector(const Vector3& v) {
    open('[');
    for (int j = 0; j < 3; ++j) value(v[j]);
    close(']');
  }
  // Little-endian bytes of an array as base64 (x86 and ARM are little-endian; checked at compile time below).
  void base64(const void* data, std::size_t bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const unsigned char* p = static_cast<const unsigned char*>(data);
    comma();
    out += '"';
    out.reserve(out.size() + (bytes + 2) / 3 * 4 + 2);
    std::size_t i = 0;
    for (; i + 2 < bytes; i += 3) {
      const unsigned v = (unsigned(p[i]) << 16) | (unsigned(p[i + 1]) << 8) | p[i + 2];
      out += table[(v >> 18) & 63], out += table[(v >> 12) & 63], out += table[(v >> 6) & 63], out += table[v & 63];
    }
    if (i + 1 == bytes) {
      const unsigned v = unsigned(p[i]) << 16;
      out += table[(v >> 18) & 63], out += table[(v >> 12) & 63], out += "==";
    } else if (i + 2 == bytes) {
      const unsigned v = (unsigned(p[i]) << 16) | (unsigned(p[i + 1]) << 8);
      out += table[(v >> 18) & 63], out += table[(v >> 12) & 63], out += table[(v >> 6) & 63], out += '=';
    }
    out += '"';
  }

 private:
  void comma() {
    if (!fresh_ && !out.empty() && out.back() != '[' && out.back() != '{' && out.back() != ':') out += ',';
    fresh_ = false;
  }
  bool fresh_ = true;
};

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the page reads the arrays as little-endian");

void replace_all(std::string& s, const std::string& what, const std::string& with) {
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + with.size()))
    s.replace(at, what.size(), with);
}

std::string html_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace

std::string replay_json(const Replay& r) {
  Json j;
  j.open('{');
  j.key("format"), j.value(std::string("heeltoe-replay-1"));
  j.key("title"), j.value(r.title);
  j.key("description"), j.value(r.description);
  j.key("scenario"), j.value(r.scenario_path);
  j.key("state"), j.value(r.state_path);
  j.key("events_file"), j.value(r.events_path);
  j.key("base"), j.value(r.base);
  j.key("scale"), j.value(r.scale);
  j.key("slope"), j.value(r.slope);
  j.key("weight"), j.value(r.weight);
  j.key("ground"), j.open('[');
  for (std::size_t i = 0; i < r.ground.size(); ++i) {
    const GroundRegion& g = r.ground[i];
    j.open('{');
    j.key("begin"), j.value(i == 0 ? -HUGE_VAL : g.x_begin);   // null: from −∞
    j.key("end"), j.value(i + 1 < r.ground.size() ? r.ground[i + 1].x_begin : HUGE_VAL);
    j.key("height"), j.value(g.height);
    j.key("friction"), j.value(g.friction);
    j.key("name"), j.value(g.name);
    j.key("normal"), j.open('[');   // the region's plane: its unit normal (+z: flat)
    for (int k = 0; k < 3; ++k) j.value(g.normal[k]);
    j.close(']');
    j.close('}');
  }
  j.close(']');
  j.key("bodies"), j.open('[');
  for (const std::string& b : r.bodies) j.value(b);
  j.close(']');
  j.key("shapes"), j.open('[');
  for (const ViewShape& s : r.shapes) {
    j.open('{');
    j.key("kind"), j.value(s.kind);
    j.key("body"), j.value(s.body);
    if (s.kind == "capsule") j.key("a"), j.vector(s.a), j.key("b"), j.vector(s.b);
    j.key("position"), j.vector(s.position);
    j.key("rotation"), j.open('[');
    for (double x : {s.rotation.x(), s.rotation.y(), s.rotation.z(), s.rotation.w()}) j.value(x);
    j.close(']');
    j.key("size"), j.vector(s.size);
    j.key("radius"), j.value(s.radius);
    j.key("length"), j.value(s.length);
    if (s.kind == "plate") j.key("heel"), j.value(s.heel), j.key("toe"), j.value(s.toe), j.key("name"), j.value(s.name);
    if (s.has_color) {
      j.key("color"), j.open('[');
      for (double x : s.rgba) j.value(x);
      j.close(']');
    }
    j.close('}');
  }
  j.close(']');
  j.key("contacts"), j.open('[');
  for (const ViewContact& c : r.contacts) {
    j.open('{');
    j.key("name"), j.value(c.name);
    j.key("kind"), j.value(c.kind);
    j.key("foot"), j.value(c.foot);
    j.close('}');
  }
  j.close(']');
  j.key("feet"), j.open('[');
  for (const std::string& f : r.feet) j.value(f);
  j.close(']');
  j.key("frames"), j.value(static_cast<double>(r.frames));
  j.key("time"), j.base64(r.time.data(), r.time.size() * sizeof(double));
  j.key("body_position"), j.base64(r.body_position.data(), r.body_position.size() * sizeof(double));
  j.key("body_rotation"), j.base64(r.body_rotation.data(), r.body_rotation.size() * sizeof(float));
  j.key("com"), j.base64(r.com.data(), r.com.size() * sizeof(double));
  j.key("contact_point"), j.base64(r.contact_point.data(), r.contact_point.size() * sizeof(double));
  j.key("contact_force"), j.base64(r.contact_force.data(), r.contact_force.size() * sizeof(float));
  j.key("contact_mode"), j.base64(r.contact_mode.data(), r.contact_mode.size());
  j.key("cop"), j.base64(r.cop.data(), r.cop.size() * sizeof(double));
  // Phase names once each, and per frame an index into them.
  std::vector<std::string> names;
  std::vector<std::uint16_t> index;
  for (const std::string& p : r.phase) {
    std::size_t k = 0;
    while (k < names.size() && names[k] != p) ++k;
    if (k == names.size()) names.push_back(p);
    index.push_back(static_cast<std::uint16_t>(std::min<std::size_t>(k, 65535)));
  }
  j.key("phase_names"), j.open('[');
  for (const std::string& n : names) j.value(n);
  j.close(']');
  j.key("phase_index"), j.base64(index.data(), index.size() * sizeof(std::uint16_t));
  j.key("events"), j.open('[');
  for (const ViewEvent& e : r.events) {
    j.open('{');
    j.key("t"), j.value(e.time);
    j.key("from"), j.value(e.from);
    j.key("to"), j.value(e.to);
    j.key("condition"), j.value(e.condition);
    j.close('}');
  }
  j.close(']');
  j.key("phases"), j.open('[');
  for (const ViewPhase& p : r.phases) {
    j.open('{');
    j.key("begin"), j.value(p.begin);
    j.key("end"), j.value(p.end);
    j.key("name"), j.value(p.name);
    j.close('}');
  }
  j.close(']');
  j.key("plot_columns"), j.open('[');
  for (const std::string& c : r.plot_columns) j.value(c);
  j.close(']');
  j.key("plot_values"), j.base64(r.plot_values.data(), r.plot_values.size() * sizeof(float));
  j.close('}');
  return j.out;
}

bool viewer_built() { return assets::kViewerBuilt; }

std::string replay_page(const Replay& r) {
  if (!assets::kViewerBuilt)
    throw Error("this heeltoe was built without the viewer's script (three.js and esbuild from npm, which "
                "tools/setup.sh installs with tools/web_env.sh): set it up and build again (docs/viewer.md)");
  std::string script;
  for (std::size_t i = 0; i < assets::kViewerScriptParts; ++i) script += assets::kViewerScript[i];
  std::string page = assets::kViewerHtml;
  const std::string title = "heeltoe view: " + r.title;
  replace_all(page, "{{title}}", html_text(title));
  // Inserted last, and each once: no placeholder is searched for inside the data or the script.
  const std::size_t style_at = page.find("<!--heeltoe:style-->");
  const std::size_t data_at = page.find("<!--heeltoe:data-->");
  const std::size_t script_at = page.find("<!--heeltoe:script-->");
  if (style_at == std::string::npos || data_at == std::string::npos || script_at == std::string::npos ||
      !(style_at < data_at && data_at < script_at))
    throw Error("the viewer's page template lacks its placeholders (a defect of this build of heeltoe)");
  std::string out;
  out.reserve(page.size() + script.size() + std::strlen(assets::kViewerCss) + 4 * r.frames * 100);
  out.append(page, 0, style_at);
  out += "<style>";
  out += assets::kViewerCss;
  out += "</style>";
  out.append(page, style_at + 20, data_at - style_at - 20);
  out += "<script type=\"application/json\" id=\"heeltoe-replay\">";
  out += replay_json(r);
  out += "</script>";
  out.append(page, data_at + 19, script_at - data_at - 19);
  out += "<script>";
  out += script;
  out += "</script>";
  out.append(page, script_at + 21, std::string::npos);
  return out;
}

}  // namespace heeltoe::cli
