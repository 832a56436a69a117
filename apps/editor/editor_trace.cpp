// The Trace panel: a picture (File > Open image..., a dropped picture, --trace) traced into a
// diffusion curve image on a worker thread (edit/trace_job.h), as `dcshape trace` does; the
// picture with the traced curves over it beside the traced render, the report's figures, and
// "Use this document", which makes the traced document the document as one undo step.
//
// Index: TracePanel · open_picture · start, cancel, poll · the panel · using the trace · the
// file name across that step.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "dcshape/edit/trace_job.h"
#include "dcshape/formats/picture.h"
#include "dcshape/render/image.h"
#include "editor_app.h"
#include "editor_common.h"

namespace dcshape::editor {

namespace {

constexpr long long kMaxPicturePixels = 16LL * 1024 * 1024;  // dcshape trace --max-pixels's default
constexpr float kImageSide = 360.0f;  // the longer side of each image in the panel, screen pixels
constexpr int kMaxTextureSide = 4096;  // larger pictures are shown subsampled

// Replaces `tex` (made if 0) by w × h 8-bit RGB pixels, rows from the top.
void upload_rgb8(unsigned& tex, int w, int h, const std::uint8_t* rgb) {
  if (!tex) glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
}

// Every `step`-th pixel of a w × h picture of `channels` floats in [0, 1] (alpha, if given,
// composited over white, as the tracer sees it), as 8-bit RGB: `out_w` × `out_h`.
std::vector<std::uint8_t> to_rgb8_subsampled(const float* rgb, int channels, const float* alpha, int w, int h, int step,
                                             int& out_w, int& out_h) {
  out_w = (w + step - 1) / step;
  out_h = (h + step - 1) / step;
  std::vector<std::uint8_t> out(std::size_t(out_w) * out_h * 3);
  for (int y = 0; y < out_h; ++y)
    for (int x = 0; x < out_w; ++x) {
      const std::size_t i = std::size_t(y * step) * w + std::size_t(x * step);
      const float a = alpha ? alpha[i] : 1.0f;
      for (int c = 0; c < 3; ++c) {
        const float v = a * std::clamp(rgb[i * std::size_t(channels) + std::size_t(c)], 0.0f, 1.0f) + (1.0f - a);
        out[(std::size_t(y) * out_w + std::size_t(x)) * 3 + std::size_t(c)] = std::uint8_t(std::lround(v * 255.0f));
      }
    }
  return out;
}

int texture_step(int w, int h) { return (std::max(w, h) + kMaxTextureSide - 1) / kMaxTextureSide; }

ImTextureID texture_id(unsigned tex) { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)); }

}  // namespace

struct EditorApp::TracePanel {
  std::string path, name;  // the picture's file as given, and its file name
  Picture picture;
  bool open = false;
  // The options (TraceOptions; threads: all cores, as dcshape trace).
  bool auto_detail = true;  // kAutoDetail: 0.5, or 1 under a budget
  float detail = 0.5f;
  int max_segments = 0;     // 0: no limit
  bool blur = true;
  TraceJob job;
  std::uint64_t taken_run = 0;  // the job's run whose outcome was taken (its result and message)
  std::shared_ptr<const TraceResult> result;  // the last finished trace of this picture
  unsigned picture_tex = 0, render_tex = 0;
  ~TracePanel() {
    for (unsigned* t : {&picture_tex, &render_tex})
      if (*t) glDeleteTextures(1, t);
  }
};

Status EditorApp::open_picture(const std::string& path) {
  PictureLimits limits;
  limits.max_pixels = kMaxPicturePixels;
  Result<Picture> picture = read_picture(path, limits);
  if (!picture) return picture.error();
  if (!trace_) trace_ = std::make_shared<TracePanel>();
  TracePanel& t = *trace_;
  t.job.cancel();  // a trace of the picture before, if one runs
  t.taken_run = t.job.status().run;  // its end is no news
  t.path = path;
  t.name = std::filesystem::path(path).filename().string();
  t.picture = std::move(*picture);
  t.result.reset();
  const Picture& p = t.picture;
  int w = 0, h = 0;
  const std::vector<std::uint8_t> rgb = to_rgb8_subsampled(p.rgb.data(), 3, p.alpha.empty() ? nullptr : p.alpha.data(),
                                                           p.width, p.height, texture_step(p.width, p.height), w, h);
  upload_rgb8(t.picture_tex, w, h, rgb.data());
  t.open = true;
  say("opened the picture " + path + " (" + std::to_string(p.width) + " × " + std::to_string(p.height) +
      "): the Trace panel traces it");
  return {};
}

std::string EditorApp::open_image_proposal() const {
  if (trace_) return trace_->path;
  if (path_.empty()) return "";
  const std::filesystem::path folder = std::filesystem::path(path_).parent_path();
  return folder.empty() ? "" : folder.string() + "/";
}

bool EditorApp::tracing() const { return trace_ && trace_->job.state() == TraceJobState::kRunning; }

std::string EditorApp::trace_activity() const { return tracing() ? "tracing " + trace_->name : std::string(); }

void EditorApp::start_trace() {
  TracePanel& t = *trace_;
  TraceOptions o;
  o.max_segments = t.max_segments;
  o.detail = t.auto_detail ? kAutoDetail : double(t.detail);
  o.blur = t.blur;
  t.job.start(t.picture, o);
}

void EditorApp::cancel_trace() {
  if (trace_) trace_->job.cancel();  // poll_trace says so
}

void EditorApp::poll_trace() {
  if (!trace_) return;
  TracePanel& t = *trace_;
  const TraceJobStatus st = t.job.status();
  if (st.run == t.taken_run || st.state == TraceJobState::kRunning || st.state == TraceJobState::kIdle) return;
  t.taken_run = st.run;
  if (st.state == TraceJobState::kCancelled) return say("trace of " + t.name + " cancelled");
  if (st.state == TraceJobState::kFailed) return say_error(t.name + ": " + st.error);
  t.result = t.job.result();
  // The render's pixels as the editor's view uploads them (and dcshape trace --png writes them).
  const Image& r = t.result->render;
  int w = r.width, h = r.height;
  std::vector<std::uint8_t> rgb;
  if (const int step = texture_step(r.width, r.height); step == 1)
    to_rgb8_into(r, rgb, &renderer_->pool());
  else
    rgb = to_rgb8_subsampled(r.data.data(), r.channels, nullptr, r.width, r.height, step, w, h);
  upload_rgb8(t.render_tex, w, h, rgb.data());
  const TraceReport& rep = t.result->report;
  char text[256];
  std::snprintf(text, sizeof text, "traced %s: %d %s, %d %s, PSNR %.2f dB, SSIM %.3f, in %.1f s", t.name.c_str(), rep.paths,
                rep.paths == 1 ? "path" : "paths", rep.segments, rep.segments == 1 ? "segment" : "segments", rep.psnr,
                rep.ssim, rep.total_ms / 1000.0);
  say(text);
}

// --- The panel.

namespace {

// The traced curves over an image of the document's canvas drawn at `origin` (screen pixels),
// `scale` screen pixels a canvas pixel: each segment in pieces of about 6 screen pixels.
void draw_curves(ImDrawList* dl, const Document& doc, ImVec2 origin, float scale) {
  const ImDrawListFlags flags = dl->Flags;
  if (doc.segment_count() > 1000) dl->Flags &= ~ImDrawListFlags_AntiAliasedLines;  // as the overlays do
  std::vector<ImVec2> pts;
  auto at = [&](Vec2 p) { return ImVec2(origin.x + float(p.x) * scale, origin.y + float(p.y) * scale); };
  for (const Path& path : doc.paths) {
    pts.clear();
    for (int s = 0; s < path.segment_count(); ++s) {
      const Cubic c = path.segment(s);
      const double len = (distance(c.p[0], c.p[1]) + distance(c.p[1], c.p[2]) + distance(c.p[2], c.p[3])) * scale;
      const int n = std::clamp(int(std::ceil(len / 6.0)), 1, 12);
      for (int k = (s == 0 ? 0 : 1); k <= n; ++k) pts.push_back(at(c.eval(double(k) / n)));
    }
    if (pts.size() >= 2) dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(120, 230, 255, 220), 0, 1.0f);
  }
  dl->Flags = flags;
}

}  // namespace

void EditorApp::draw_trace_panel() {
  if (!trace_ || !trace_->open) return;
  TracePanel& t = *trace_;
  const Picture& pic = t.picture;
  ImGui::SetNextWindowPos(ImVec2(20, 30), ImGuiCond_Appearing);
  const std::string title = "Trace " + t.name + "###trace panel";
  bool open = true;
  if (!ImGui::Begin(title.c_str(), &open, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    if (!open) t.open = false;
    return;
  }
  ImGui::Text("%s: %d × %d pixels, %s %s %d-bit%s", t.name.c_str(), pic.width, pic.height, pic.format.c_str(),
              pic.colour_type.c_str(), pic.bit_depth, pic.alpha.empty() ? "" : " (over white)");
  // The options, as dcshape trace's: --detail, --max-segments, --no-blur.
  ImGui::PushItemWidth(200);
  float detail = t.auto_detail ? (t.max_segments > 0 ? 1.0f : 0.5f) : t.detail;
  ImGui::BeginDisabled(t.auto_detail);
  if (ImGui::SliderFloat("Detail", &detail, 0.0f, 1.0f, "%.2f")) t.detail = detail;
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("How much of the picture to keep: 0 strong edges and loose curves, 1 faint edges and tight curves");
  ImGui::SameLine();
  if (ImGui::Checkbox("auto", &t.auto_detail) && !t.auto_detail) t.detail = detail;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("0.5, or 1 under a segment budget (what dcshape trace uses)");
  if (ImGui::InputInt("Max segments", &t.max_segments, 100, 1000)) t.max_segments = std::clamp(t.max_segments, 0, 10000000);
  ImGui::SameLine();
  ImGui::TextDisabled("0: no limit");
  ImGui::PopItemWidth();
  ImGui::Checkbox("Blur", &t.blur);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Estimate each edge's blur (off: sharp curves, no blur stops)");
  // What a button asks for runs after the panel is drawn (using the trace replaces the session).
  bool trace = false, use = false, close = false;
  trace = ImGui::Button("Trace");
  ImGui::SameLine();
  ImGui::BeginDisabled(!t.result);
  use = ImGui::Button("Use this document");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("The traced document replaces the document: one undo step, unsaved until you save it");
  ImGui::SameLine();
  close = ImGui::Button("Close");

  const TraceJobStatus st = t.job.status();
  if (st.state == TraceJobState::kRunning) {
    char label[64];
    std::snprintf(label, sizeof label, "%d %% (%s)", int(std::lround(100 * st.fraction)),
                  st.stage.empty() ? "starting" : st.stage.c_str());
    ImGui::ProgressBar(float(st.fraction), ImVec2(240, 0), label);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) cancel_trace();
    ImGui::SameLine();
    ImGui::Text("%.1f s (Escape cancels)", st.seconds);
  } else if (st.state == TraceJobState::kFailed) {
    ImGui::AlignTextToFramePadding();  // the row as high as the progress bar's: the images stay put
    ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.45f, 1.0f), "%s", st.error.c_str());
  } else if (t.result) {
    const TraceReport& rep = t.result->report;
    ImGui::AlignTextToFramePadding();
    ImGui::Text("%d %s, %d %s, PSNR %.2f dB, SSIM %.3f, %.1f s (detail %.2f)", rep.paths, rep.paths == 1 ? "path" : "paths",
                rep.segments, rep.segments == 1 ? "segment" : "segments", rep.psnr, rep.ssim, rep.total_ms / 1000.0,
                rep.detail);
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      ImGui::Text("%d junctions, %zu colour stops, %zu blur stops", rep.junctions, rep.color_stops, rep.blur_stops);
      for (const TraceStageTime& s : rep.times) ImGui::Text("%-8s %8.0f ms", s.stage.c_str(), s.ms);
      ImGui::EndTooltip();
    }
  } else {
    ImGui::AlignTextToFramePadding();
    ImGui::TextDisabled(st.state == TraceJobState::kCancelled ? "cancelled" : "not traced yet");
  }

  // The picture (with the traced curves over it) and the traced render, the same size.
  const float scale = std::min(kImageSide / float(std::max(pic.width, pic.height)), 4.0f);
  const ImVec2 size(float(pic.width) * scale, float(pic.height) * scale);
  ImGui::BeginGroup();
  ImGui::TextUnformatted(t.result ? "Picture and traced curves" : "Picture");
  ImGui::Image(texture_id(t.picture_tex), size);
  if (t.result) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->PushClipRect(ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), true);
    draw_curves(dl, t.result->document, ImGui::GetItemRectMin(), scale);
    dl->PopClipRect();
  }
  ImGui::EndGroup();
  ImGui::SameLine();
  ImGui::BeginGroup();
  ImGui::TextUnformatted("Traced render");
  if (t.result) {
    ImGui::Image(texture_id(t.render_tex), size);
  } else {
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::Dummy(size);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(p0, ImVec2(p0.x + size.x, p0.y + size.y), IM_COL32(24, 24, 28, 255));
    dl->AddRect(p0, ImVec2(p0.x + size.x, p0.y + size.y), IM_COL32(255, 255, 255, 60));
    const char* hint = "Trace makes it";
    const ImVec2 ts = ImGui::CalcTextSize(hint);
    dl->AddText(ImVec2(p0.x + (size.x - ts.x) / 2, p0.y + (size.y - ts.y) / 2), IM_COL32(255, 255, 255, 110), hint);
  }
  ImGui::EndGroup();
  ImGui::End();

  if (trace) start_trace();
  if (use) use_trace();
  if (close || !open) {
    cancel_trace();
    t.open = false;
  }
}

void EditorApp::show_trace_panel_menu_item() {
  bool shown = trace_ && trace_->open;
  if (ImGui::MenuItem("Trace panel", nullptr, &shown, trace_ != nullptr)) trace_->open = shown;
}

// --- Using the trace.

void EditorApp::use_trace() {
  if (!trace_ || !trace_->result) return;
  if (session_->modified() || animation_modified()) {  // asked first, as Open asks
    pending_ = Pending::kUseTrace;
    return;
  }
  apply_trace();
}

void EditorApp::apply_trace() {
  if (!trace_ || !trace_->result) return;
  const std::string before = path_;
  // The step holds the document before, its rig and animation; the traced one has no file yet:
  // Save asks for a name (the picture's, .xml).
  const std::uint64_t step = session_->replace_whole_document(trace_->result->document, "use the trace of " + trace_->name);
  traced_step_ = NamedStep{step, before, "", true};
  path_.clear();
  untitled_path_ = std::filesystem::path(trace_->path).replace_extension(".xml").string();
  reset_tool_state();  // the view fits the new canvas
  trace_->open = false;  // the document shows it now; View > Trace panel shows the panel again
  say("the trace of " + trace_->name + " is the document, not saved yet (Save asks for a name; Undo brings back " +
      (before.empty() ? std::string("the document before") : before) + ")");
}

void EditorApp::follow_traced_step() {
  if (!traced_step_) return;
  NamedStep& n = *traced_step_;
  const bool applied = session_->step_applied(n.step);
  if (applied == n.applied) return;
  if (applied) {  // redone: the traced document's name (none until it is saved)
    n.before = path_;
    path_ = n.after;
  } else {  // undone: the file the document before came from
    n.after = path_;
    path_ = n.before;
  }
  n.applied = applied;
  need_fit_ = true;  // the canvas changed size
}

}  // namespace dcshape::editor
