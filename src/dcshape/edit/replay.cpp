#include "dcshape/edit/replay.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/json_depth.h"

namespace dcshape {

Result<Replay> parse_replay(const std::string& text, const std::string& name) {
  using nlohmann::json;
  if (const std::size_t at = json_too_deep_at(text); at != std::string::npos)
    return Error{name + ": arrays and objects nested deeper than " + std::to_string(kMaxJsonDepth) +
                 " levels (at byte " + std::to_string(at) + "); a replay needs 4"};
  json j;
  try {
    j = json::parse(text);
  } catch (const std::exception& e) {
    return Error{name + ": not valid JSON: " + e.what()};
  }
  auto bad = [&](const std::string& where, const std::string& what) { return Error{name + ": " + where + ": " + what}; };
  if (!j.is_object()) return bad("top level", "expected an object");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<long long>() != 1)
    return bad("version", "expected 1");
  Replay r;
  if (j.contains("window")) {
    const json& w = j["window"];
    if (!w.is_array() || w.size() != 2 || !w[0].is_number_integer() || !w[1].is_number_integer())
      return bad("window", "expected [width, height] integers");
    const long long ww = w[0].get<long long>(), wh = w[1].get<long long>();
    if (ww < 64 || wh < 64 || ww > 8192 || wh > 8192) return bad("window", "each side must be in 64..8192 pixels");
    r.width = int(ww);
    r.height = int(wh);
  }
  if (!j.contains("events") || !j["events"].is_array()) return bad("events", "expected an array");
  if (j["events"].size() > 1000000) return bad("events", "more than 10^6 events");
  int index = 0;
  for (const json& e : j["events"]) {
    const std::string where = "events[" + std::to_string(index++) + "]";
    if (!e.is_object()) return bad(where, "expected an object");
    ReplayEvent ev;
    if (!e.contains("frame") || !e["frame"].is_number_integer() || e["frame"].get<long long>() < 0 ||
        e["frame"].get<long long>() > 10000000)
      return bad(where + ".frame", "expected an integer in 0..10^7");
    ev.frame = e["frame"].get<int>();
    // (A "type" that is not a string threw out of json::value; found by fuzz/replay_fuzz.cpp.)
    const std::string type = e.contains("type") && e["type"].is_string() ? e["type"].get<std::string>() : std::string();
    if (type == "mouse_move") ev.type = ReplayEvent::Type::kMouseMove;
    else if (type == "mouse_down") ev.type = ReplayEvent::Type::kMouseDown;
    else if (type == "mouse_up") ev.type = ReplayEvent::Type::kMouseUp;
    else if (type == "scroll") ev.type = ReplayEvent::Type::kScroll;
    else if (type == "key") ev.type = ReplayEvent::Type::kKey;
    else if (type == "idle") ev.type = ReplayEvent::Type::kIdle;
    else if (type == "text") ev.type = ReplayEvent::Type::kText;
    else if (type == "wait") ev.type = ReplayEvent::Type::kWait;
    else return bad(where + ".type", "expected mouse_move, mouse_down, mouse_up, scroll, key, text, idle or wait");
    for (const char* k : {"pos", "canvas"}) {
      if (!e.contains(k)) continue;
      const json& p = e[k];
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
          !std::isfinite(p[0].get<double>()) || !std::isfinite(p[1].get<double>()))
        return bad(where + "." + k, "expected [x, y] numbers");
      if (ev.has_pos) return bad(where, "give either pos or canvas, not both");
      ev.has_pos = true;
      ev.canvas = std::string(k) == "canvas";
      ev.pos = {p[0].get<double>(), p[1].get<double>()};
    }
    if (e.contains("button")) {
      const std::string b = e["button"].is_string() ? e["button"].get<std::string>() : "";
      if (b == "left") ev.button = 0;
      else if (b == "right") ev.button = 1;
      else if (b == "middle") ev.button = 2;
      else return bad(where + ".button", "expected left, right or middle");
    }
    if (e.contains("delta")) {
      if (!e["delta"].is_number() || !std::isfinite(e["delta"].get<double>())) return bad(where + ".delta", "expected a number");
      ev.delta = e["delta"].get<double>();
    }
    if (ev.type == ReplayEvent::Type::kIdle) {
      if (!e.contains("seconds") || !e["seconds"].is_number() || !(e["seconds"].get<double>() >= 0) ||
          !(e["seconds"].get<double>() <= 60))
        return bad(where + ".seconds", "expected a number of seconds in 0..60");
      ev.seconds = e["seconds"].get<double>();
    }
    if (ev.type == ReplayEvent::Type::kWait) {
      ev.seconds = kDefaultWaitSeconds;
      if (e.contains("seconds")) {
        if (!e["seconds"].is_number() || !(e["seconds"].get<double>() >= 0) || !(e["seconds"].get<double>() <= 600))
          return bad(where + ".seconds", "expected the longest wait, a number of seconds in 0..600");
        ev.seconds = e["seconds"].get<double>();
      }
    }
    if (ev.type == ReplayEvent::Type::kText) {
      if (!e.contains("text") || !e["text"].is_string() || e["text"].get<std::string>().empty())
        return bad(where + ".text", "expected the characters typed, a string");
      ev.text = e["text"].get<std::string>();
    }
    if (ev.type == ReplayEvent::Type::kKey) {
      if (!e.contains("key") || !e["key"].is_string() || e["key"].get<std::string>().empty())
        return bad(where + ".key", "expected a key name");
      ev.key = e["key"].get<std::string>();
    }
    if (e.contains("mods")) {
      if (!e["mods"].is_array()) return bad(where + ".mods", "expected an array of ctrl, shift, alt");
      for (const json& m : e["mods"]) {
        const std::string s = m.is_string() ? m.get<std::string>() : "";
        if (s == "ctrl") ev.ctrl = true;
        else if (s == "shift") ev.shift = true;
        else if (s == "alt") ev.alt = true;
        else return bad(where + ".mods", "expected ctrl, shift or alt");
      }
    }
    if ((ev.type == ReplayEvent::Type::kMouseMove || ev.type == ReplayEvent::Type::kMouseDown ||
         ev.type == ReplayEvent::Type::kMouseUp) && !ev.has_pos && ev.type == ReplayEvent::Type::kMouseMove)
      return bad(where, "mouse_move needs pos or canvas");
    r.events.push_back(ev);
  }
  std::stable_sort(r.events.begin(), r.events.end(), [](const ReplayEvent& a, const ReplayEvent& b) { return a.frame < b.frame; });
  return r;
}

std::string write_replay(const Replay& replay) {
  using nlohmann::json;
  static const char* types[] = {"mouse_move", "mouse_down", "mouse_up", "scroll", "key", "idle", "text", "wait"};
  static const char* buttons[] = {"left", "right", "middle"};
  std::string out = "{\"version\": 1, \"window\": [" + std::to_string(replay.width) + ", " +
                    std::to_string(replay.height) + "], \"events\": [";
  for (std::size_t i = 0; i < replay.events.size(); ++i) {
    const ReplayEvent& e = replay.events[i];
    json j = json::object();
    j["frame"] = e.frame;
    j["type"] = types[int(e.type)];
    if (e.has_pos) j[e.canvas ? "canvas" : "pos"] = {e.pos.x, e.pos.y};
    if (e.type == ReplayEvent::Type::kMouseDown || e.type == ReplayEvent::Type::kMouseUp) j["button"] = buttons[e.button];
    if (e.type == ReplayEvent::Type::kScroll) j["delta"] = e.delta;
    if (e.type == ReplayEvent::Type::kKey) j["key"] = e.key;
    if (e.type == ReplayEvent::Type::kIdle || e.type == ReplayEvent::Type::kWait) j["seconds"] = e.seconds;
    if (e.type == ReplayEvent::Type::kText) j["text"] = e.text;
    json mods = json::array();
    if (e.ctrl) mods.push_back("ctrl");
    if (e.shift) mods.push_back("shift");
    if (e.alt) mods.push_back("alt");
    if (!mods.empty()) j["mods"] = mods;
    out += (i ? ",\n  " : "\n  ") + j.dump(-1, ' ', false, json::error_handler_t::replace);
  }
  out += "\n]}\n";
  return out;
}

ReplayRecorder::ReplayRecorder(int window_w, int window_h) {
  replay_.width = window_w;
  replay_.height = window_h;
  last_.mouse = {-1e9, -1e9};
}

void ReplayRecorder::frame(const InputFrame& in) {
  auto event = [&](ReplayEvent::Type t) {
    ReplayEvent e;
    e.frame = frame_;
    e.type = t;
    e.ctrl = in.ctrl;
    e.shift = in.shift;
    e.alt = in.alt;
    return e;
  };
  const bool moved = !(in.mouse == last_.mouse) && is_finite(in.mouse);
  if (moved) {
    ReplayEvent e = event(ReplayEvent::Type::kMouseMove);
    e.has_pos = true;
    e.pos = in.mouse;
    replay_.events.push_back(e);
  }
  for (int b = 0; b < 3; ++b)
    if (in.down[b] != last_.down[b]) {
      ReplayEvent e = event(in.down[b] ? ReplayEvent::Type::kMouseDown : ReplayEvent::Type::kMouseUp);
      e.button = b;
      replay_.events.push_back(e);
    }
  if (in.wheel != 0) {
    ReplayEvent e = event(ReplayEvent::Type::kScroll);
    e.delta = in.wheel;
    replay_.events.push_back(e);
  }
  for (const std::string& k : in.keys) {
    ReplayEvent e = event(ReplayEvent::Type::kKey);
    e.key = k;
    replay_.events.push_back(e);
  }
  if (!in.text.empty()) {
    ReplayEvent e = event(ReplayEvent::Type::kText);
    e.text = in.text;
    replay_.events.push_back(e);
  }
  last_ = in;
  ++frame_;
}

Result<Replay> read_replay(const std::string& path) {
  Result<std::string> text = read_file(path);
  if (!text) return text.error();
  return parse_replay(*text, path);
}

}  // namespace dcshape
