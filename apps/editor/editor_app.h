// EditorApp: the editor's window contents — menus, tools, overlays, status bar — over an
// EditorSession (dcshape/edit/session.h), which holds everything that is edited. Input is read
// from Dear ImGui's IO each frame, so that a replay (which writes the same IO) and a user go
// through the same path.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "dcshape/edit/cage_draft.h"
#include "dcshape/edit/recovery.h"
#include "dcshape/edit/replay.h"
#include "dcshape/edit/session.h"
#include "dcshape/edit/view.h"
#include "dcshape/render/renderer.h"

struct ImDrawList;
struct ImVec2;

namespace dcshape::editor {

enum class Tool { kLocal, kHandles, kCage, kSelect, kPen };

class EditorApp {
 public:
  /// `path` may be empty (an empty canvas until a file is opened).
  /// Autosaves go to `recovery` every `autosave_seconds` while a drag runs and after every
  /// completed step (autosave_seconds ≤ 0: never).
  explicit EditorApp(RecoveryStore recovery = RecoveryStore(), double autosave_seconds = 30.0);
  ~EditorApp();
  /// Opens a document now (unsaved changes are lost: request_open asks first). If a recovery of
  /// the file exists, the editor offers it.
  Status open(const std::string& path);
  Status load_rig(const std::string& path);
  /// Opens an animation file (formats/animation_json.h): its document (unsaved changes are lost:
  /// request_open asks first) and its rig, and shows its timeline; posing waits for the bind.
  Status open_animation(const std::string& path);
  /// Writes the timeline's animation to `path` (JSON, the rig inline; the document named
  /// relative to it: the open file when it holds the animation's rest document, else the rest
  /// document written beside it as <name>.rest.xml).
  Status save_animation(const std::string& path);
  /// Opens a document (.xml) or an animation (.json with "keys"), asking first about unsaved
  /// changes, loads a rig (other .json), or shows a picture in the Trace panel (.png, .jpg,
  /// .jpeg, or a PNG or JPEG signature: open_picture): what File > Open, drag and drop and the
  /// command line do.
  void request_open(const std::string& path);
  /// Reads the picture at `path` (PNG or JPEG, formats/picture.h; at most 16 Mpx, as `dcshape
  /// trace`) and shows it in the Trace panel, ready to trace; the document is not touched.
  /// File > Open image..., a dropped picture, --trace. Errors: the reader's ("x.png: it starts
  /// with ..."), nothing changes.
  Status open_picture(const std::string& path);
  /// Quits, asking first about unsaved changes (Ctrl+Q, closing the window).
  void request_quit();

  /// Input recording (File > Record input, --record): the devices' state of this frame.
  bool recording() const { return recorder_ != nullptr; }
  void start_recording(int window_w, int window_h, const std::string& path = "");
  void record(const InputFrame& in) {
    if (recorder_) recorder_->frame(in);
  }
  /// Writes the recording to `path` (or the path given to start_recording) and stops.
  Status stop_recording(const std::string& path = "");

  /// One frame: handle input, draw the UI (between ImGui::NewFrame and ImGui::Render), render
  /// the image if the document changed. `window_w/h` in pixels.
  void frame(int window_w, int window_h);

  /// The view, for mapping replay positions given in canvas pixels.
  const View& view() const { return view_; }
  bool wants_quit() const { return quit_; }
  /// True while binding or a trace runs or an image is pending (replays wait for them before
  /// a screenshot, and at a "wait" event).
  bool busy() const;
  /// What busy() waits for, in words ("tracing", "binding", ...; "" when not busy), for messages.
  std::string busy_with() const;
  EditorSession* session() { return session_.get(); }
  void set_tool(Tool t) { tool_ = t; }
  /// Resolution of the image while dragging, relative to the view's (0, 1]; ≤ 0: automatic
  /// (the full resolution while its renders take at most kDragBudgetMs, else min(0.5,
  /// √(65536 / view pixels)): about 256² pixels).
  void set_preview_scale(double s) { preview_scale_ = s; }
  double last_render_ms() const { return render_ms_; }
  /// The last texture upload (8-bit conversion and glTexSubImage2D), ms; 0 in a frame without.
  double last_upload_ms() const { return upload_ms_; }
  bool showing_preview() const { return image_preview_; }
  bool dragging() const { return session_->dragging_handle() || session_->dragging_local(); }
  /// Playback of the timeline (Space): animation frames shown and the real seconds of the last
  /// (or current) play, for --frame-stats.
  bool playing() const { return playing_; }
  int played_frames() const { return played_frames_; }
  double played_seconds() const;

  /// The clock messages fade and wheel gestures end by, seconds (default: the steady clock; a
  /// replay passes one that advances 1/60 s a frame, so that it runs the same at any speed).
  void set_clock(std::function<double()> clock) { clock_ = std::move(clock); }
  /// The status bar's message as drawn this frame (empty once it has faded), for tests.
  std::string status_message() const;
  /// True when the next frame would differ from this one without any input (binding, an
  /// export, a message to fade, an image to render, a gesture to end): the main loop waits
  /// for events otherwise. `seconds` (if given) receives how long it may wait at most.
  bool animating(double* seconds = nullptr) const;
 private:
  void handle_canvas_input();
  void handle_shortcuts();
  void draw_menu();
  void draw_overlays();
  void draw_cage_overlay(ImDrawList* dl);
  void draw_mesh_overlay(ImDrawList* dl);
  void update_weights_texture();
  void cage_tool_input(Vec2 cm, double pick_radius);
  void default_cage();
  void follow_drag(Vec2 cm);
  void close_draft();
  /// The weight function shown by the weights overlay (cage vertices first), or −1.
  int selected_function() const;
  void draw_status(int window_w, int window_h);
  void draw_help();
  // Authoring (editor_author.cpp): the pen tool, the selected path's stop markers (dragged along
  // the curve), the eyedropper, the Path panel.
  struct StopRef {
    enum Kind { kLeft, kRight, kBlur };
    int path = -1;
    Kind kind = kLeft;
    int index = 0;
  };
  int single_selected_path() const;  // the one selected path with segments, or −1
  std::optional<Rgb> image_colour_at(Vec2 canvas) const;  // the image on screen there, 0–255
  Vec2 stop_marker(const Path& p, double u, bool left) const;  // canvas pixels
  bool stop_marker_input(Vec2 cm);  // true: the mouse went to a stop marker
  void set_selected_stop_colour(Rgb c, const std::string& label, const std::string& key = "");
  void eyedropper_input(Vec2 cm);
  std::vector<Vec2> pen_points(bool closed) const;
  void finish_pen(bool closed);
  void pen_tool_input(Vec2 cm);
  void draw_author_overlay(ImDrawList* dl);
  void draw_path_panel(int window_w);
  // Right-click on a curve in the select tool: split the segment there, delete the joint there,
  // join this end to another (the next click on an end), reverse, duplicate, delete.
  bool path_context_input(Vec2 cm);  // true: the click was the menu's or the join's
  void draw_path_context_menu();
  Pick context_pick_;
  std::optional<PathEnd> join_from_;  // an end waiting for the end to join it to
  std::uint64_t join_generation_ = 0;  // the session's generation when it began
  StopRef selected_stop_;
  bool dragging_stop_ = false, eyedropper_ = false;
  int stop_gesture_ = 0, panel_gesture_ = 0;
  std::vector<Vec2> pen_anchor_, pen_in_, pen_out_;  // canvas pixels
  bool pen_dragging_ = false;
  // The timeline strip (editor_timeline.cpp): time cursor, key markers, play/pause, the video
  // export's progress; its shortcuts; playback, one animation frame at a time at real speed.
  static constexpr float kTimelineHeight = 58.0f;
  void draw_timeline(int window_w, int window_h);
  void timeline_shortcuts();
  void play_frame();
  void set_playing(bool play);
  void go_to_time(double t);  // poses the rig there (stops playback); errors go to the status bar
  void set_key_here();
  void delete_key_here();
  void draw_animation_menu();
  // What Save animation and Export video propose: the animation file opened or saved, else
  // NAME_animation.json beside the document NAME.xml; the video: the same with .mp4.
  std::string default_animation_path() const;
  std::string default_video_path() const;
  void start_video_export(const std::string& path);
  void cancel_video_export();
  void poll_video_export();
  bool playing_ = false;
  double play_clock0_ = 0, play_time0_ = 0, play_real0_ = 0, play_real_end_ = 0;
  int played_frames_ = 0, shown_frame_ = -1;
  // Playback's resolution relative to the view's, its renders' running average (ms), frames
  // shown and skipped since the last look at the resolution (play_frame).
  double play_factor_ = 1.0, play_ms_ = 0;
  int play_renders_ = 0, play_shown_ = 0, play_skips_ = 0;
  int selected_key_ = -1;     // the key marker selected on the strip, −1: none
  int dragged_key_ = -1;      // a key marker being dragged along the strip
  double dragged_key_time_ = 0;
  bool scrubbing_ = false;
  bool space_tap_ = false;    // Space went down with no click since: its release plays or pauses
  std::optional<Keyframe> copied_pose_;
  std::string animation_path_;  // the animation file last opened or saved
  std::string animation_document_;  // the document file it names (saving over it is refused)
  std::shared_ptr<const Timeline> saved_timeline_;  // the timeline as last opened or saved
  bool animation_modified() const {
    return session_->timeline() != nullptr && session_->shared_timeline() != saved_timeline_;
  }
  struct VideoJob;
  std::shared_ptr<VideoJob> video_;
  std::string video_path_;
  int video_total_ = 0;  // frames of the export running
  // The Trace panel (editor_trace.cpp): a picture traced on a worker thread (edit/trace_job.h)
  // with the panel's options; the picture with the traced curves over it beside the traced
  // render and the report's figures; "Use this document" makes the traced document the
  // document, one undo step (asking first about unsaved changes).
  struct TracePanel;
  std::shared_ptr<TracePanel> trace_;  // made by the first open_picture, kept after Close
  void draw_trace_panel();
  void show_trace_panel_menu_item();  // View > Trace panel (once a picture was opened)
  void start_trace();
  void cancel_trace();
  bool tracing() const;
  std::string trace_activity() const;  // "tracing coffee.png" for the status bar (the panel has the rest)
  void poll_trace();        // a finished trace: its result shown, a message
  void use_trace();         // asks first about unsaved changes (Pending::kUseTrace)
  void apply_trace();       // the traced document becomes the document
  // "Use this document" replaced a document (from file `before`, maybe "") by a traced one that
  // has no file yet: the file name follows undo and redo of that step (`after`: the name the
  // traced document had when it was last undone).
  struct NamedStep {
    std::uint64_t step = 0;
    std::string before, after;
    bool applied = true;
  };
  std::optional<NamedStep> traced_step_;
  void follow_traced_step();
  // What Save as proposes for a document without a file: the traced picture's name, .xml.
  std::string untitled_path_;
  std::string save_as_proposal() const { return path_.empty() ? untitled_path_ : path_; }
  // What Open image proposes: the last picture opened, else the document's folder.
  std::string open_image_proposal() const;
  void reset_tool_state();  // selections, drafts and drags that name the document's parts
  void draw_path_prompt();
  bool draw_file_list();  // true: a file was double-clicked
  void draw_confirm();
  void draw_recovery_offer();
  void autosave();
  void start_export(const std::string& path);
  void cancel_export();
  void poll_export();
  void run_pending();
  void update_image();
  void upload_texture();
  // What the image on screen shows: the whole image's size at `scale` and the window of it
  // that the view shows.
  struct ViewRender {
    double scale = 0;
    int full_w = 0, full_h = 0;
    PixelRect window;
  };
  ViewRender view_render(double scale) const;
  static constexpr double kMinViewScale = 1.0 / 16.0, kMaxViewScale = 64.0;
  // A drag renders at full resolution while its renders take at most this (ms): a frame of 30 FPS
  // less the ~5 ms the rest of a frame takes (docs/performance.md); else a preview.
  static constexpr double kDragBudgetMs = 28.0;
  // After a zoom or pan the view is rendered once it has been still this long (seconds); until
  // then the last image is drawn stretched into place.
  static constexpr double kViewSettleSeconds = 0.12;
  ViewRender shown_, view_changed_to_;
  double last_view_change_ = -1;
  double drag_full_ms_ = -1;  // full-resolution drag renders, running average; −1: none yet
  int preview_frames_ = 0;    // preview frames of this drag
  std::uint64_t rendered_generation_ = ~std::uint64_t(0);
  std::pair<Vec2, Vec2> tex_box_;  // canvas pixels the image covers (top left, bottom right)
  bool save(const std::string& path);
  void fit();

  std::string path_;
  std::unique_ptr<EditorSession> session_;
  // The view's renderer (warm from frame to frame) on two threads. When a drag or a play ends
  // it is replaced by a fresh one and the view rendered again, as `dcshape render` renders
  // (a warm start converges to within 1/255 of that, not onto it).
  std::shared_ptr<ThreadPool> render_pool_ = std::make_shared<ThreadPool>(2);
  std::unique_ptr<Renderer> renderer_ = std::make_unique<Renderer>(render_pool_);
  bool was_dragging_ = false;  // a drag or a play was running at the last update_image
  Image image_;
  Topology topology_;  // of the document as last rendered (junction overlay)
  std::size_t topology_paths_ = 0;  // paths of the document topology_ was found for
  unsigned texture_ = 0;
  int tex_w_ = 0, tex_h_ = 0;
  bool image_dirty_ = true;
  bool image_preview_ = false;  // the image on screen is the preview resolution
  double render_ms_ = 0, upload_ms_ = 0;
  std::vector<std::uint8_t> upload_rgb_;  // the 8-bit pixels uploaded, kept between frames
  double preview_scale_ = 0;  // ≤ 0: about 256² pixels
  View view_;
  bool need_fit_ = true;
  int win_w_ = 0, win_h_ = 0;
  Tool tool_ = Tool::kHandles;  // a first click adds a handle: it changes no curve
  int selected_handle_ = -1;
  int selected_cage_vertex_ = -1;
  // The selected handle's gizmo: a ring to turn it (Shift snaps to 15°) and a square on the
  // ring to scale it. What the drag in progress does with the handle.
  enum class Gizmo { kNone, kMove, kRotate, kScale };
  Gizmo gizmo_ = Gizmo::kNone;
  double gizmo_angle0_ = 0, gizmo_rotate0_ = 0, gizmo_radius0_ = 1, gizmo_scale0_ = 1;
  static constexpr float kGizmoRadius = 34.0f;  // screen pixels
  Gizmo gizmo_part_at(Vec2 window_pos) const;   // which part of the gizmo is under the mouse
  void handle_tool_input(Vec2 cm);
  // The select tool (S): a click picks a path (Shift adds or removes it), a drag on the canvas
  // draws a box (Alt: a lasso) that selects the paths wholly inside (Shift adds them).
  void select_tool_input(Vec2 cm);
  void select(Selection paths, bool add);
  void bind_selection();
  void draw_selection(ImDrawList* dl);
  // `path` as a polyline in window pixels: each segment in pieces of about `piece_px` on
  // screen, 1 to `max_pieces`.
  void window_polyline(const Path& path, double piece_px, int max_pieces, std::vector<ImVec2>& out) const;
  enum class Area { kNone, kPending, kBox, kLasso };
  Area area_ = Area::kNone;
  bool area_add_ = false;
  Vec2 area_start_;               // canvas pixels
  std::vector<Vec2> lasso_;       // canvas pixels
  std::string group_name_;        // the last group named (Select > Add selection to group)
  void gizmo_drag(Vec2 mouse);
  // Alt / Shift + wheel over a handle turns / scales it; the notches of one gesture are one
  // step, which ends when the modifier is released, the mouse moves off, or 0.6 s pass.
  bool wheel_gesture_ = false;
  double wheel_gesture_end_ = 0;
  void wheel_input(Vec2 mouse, Vec2 cm);
  void end_wheel_gesture();
  int local_drag_path_ = -1;  // the path of the local drag in progress
  Pick hover_;                // what a local drag would take now (drawn before the button goes down)
  bool show_numbers_ = false; // handle and cage vertex numbers (N)
  void draw_handles(ImDrawList* dl);
  void draw_hover(ImDrawList* dl);
  void draw_weights_legend(ImDrawList* dl);
  bool canvas_mouse_ = false; // the mouse is over the canvas, not over a window or a popup
  CageDraft draft_;
  bool panning_ = false;
  bool show_paths_ = true, show_points_ = false, show_junctions_ = true, show_handles_ = true, show_help_ = false;
  bool show_mesh_ = false, show_weights_ = false;
  // The overlays' mesh as deformed now, and the weights texture, for the document as last drawn.
  const Eigen::MatrixX2d& deformed_mesh(const Deformer& def);
  Eigen::MatrixX2d mesh_vertices_;
  bool mesh_dirty_ = true;  // mesh_vertices_ are out of date (the document changed)
  std::vector<std::pair<int, int>> mesh_edges_;
  const Deformer* edges_of_ = nullptr;  // whose mesh mesh_edges_ are
  unsigned weights_texture_ = 0;
  int weights_function_ = -1;  // drawn in weights_texture_, −1: none
  bool weights_dirty_ = true;
  std::pair<Vec2, Vec2> weights_box_;  // canvas pixels the texture covers (top left, bottom right)
  bool quit_ = false;
  // Status messages: the last one shows in the status bar until it fades (info after
  // kInfoSeconds, errors after kErrorSeconds), cut to the bar's width with the whole text on
  // hover; View > Messages lists the last ones. What is going on now (a drag, a bind) is not a
  // message: the bar says it from the state every frame.
  struct Message {
    std::string text;
    bool error = false;
    double at = 0;
  };
  static constexpr double kInfoSeconds = 4.0, kErrorSeconds = 10.0;
  void say(const std::string& text);
  void say_error(const std::string& text);
  bool message_visible() const;
  Message message_;
  std::deque<Message> message_log_;
  bool show_messages_ = false;
  std::function<double()> clock_;
  double clock() const;
  // Why `what` ("handle 3", "the cage") cannot be dragged now, for the status bar.
  std::string not_draggable(const std::string& what) const;
  std::string activity() const;  // what is going on now, for the status bar ("" when idle)
  void draw_messages();
  // Path prompt (Open / Save as / Export / rig): what it is for and the text typed.
  enum class Prompt { kNone, kOpen, kSaveAs, kExport, kLoadRig, kSaveRig, kSaveRecording, kGroupName, kLoadAnimation,
                      kSaveAnimation, kExportVideo, kTiming, kOpenImage };
  Prompt prompt_ = Prompt::kNone;
  char prompt_text_[1024] = {};
  double fps_ = 0, last_frame_time_ = 0;
  // What waits for the answer to "unsaved changes": open `pending_path_`, quit, or use the trace.
  enum class Pending { kNone, kOpen, kQuit, kUseTrace };
  Pending pending_ = Pending::kNone;
  std::string pending_path_;
  // Recording and recovery.
  std::unique_ptr<ReplayRecorder> recorder_;
  std::string record_path_;
  RecoveryStore recovery_;
  double autosave_seconds_;
  std::uint64_t autosaved_generation_ = 0;
  double last_autosave_ = 0;
  std::optional<Recovered> recovery_offer_;
  // The PNG export running in the background.
  struct ExportJob;
  std::shared_ptr<ExportJob> export_;
  std::string export_path_;
  double export_scale_ = 1.0;
};

}  // namespace dcshape::editor
