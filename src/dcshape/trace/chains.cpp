// Index: walking the edge pixels into raw chains · where a chain's end touches another chain ·
// splitting at those places into nodes · short chains dropped or collapsed · points, smoothing
// and the chains' statistics.
#include "dcshape/trace/chains.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dcshape {

namespace {

constexpr int kDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};  // the 4-neighbours first
constexpr int kDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};

struct UnionFind {
  std::vector<int> parent;
  int make() {
    parent.push_back(int(parent.size()));
    return parent.back();
  }
  int find(int a) {
    while (parent[std::size_t(a)] != a) a = parent[std::size_t(a)] = parent[std::size_t(parent[std::size_t(a)])];
    return a;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::size_t(std::max(a, b))] = std::min(a, b);
  }
};

struct Raw {
  std::vector<std::size_t> pixels;
  bool closed = false;
  int node[2] = {-1, -1};  // front, back
};

class Linker {
 public:
  explicit Linker(const EdgeMap& e) : e_(e), W_(e.width), H_(e.height) {
    owner_.assign(e.edge.size(), -1);
    at_.assign(e.edge.size(), -1);
  }

  void walk_all() {
    // Seeds: the ends of open chains first (one edge neighbour), then whatever is left (loops,
    // and runs between crossings), in raster order.
    for (int pass = 0; pass < 2; ++pass)
      for (int y = 0; y < H_; ++y)
        for (int x = 0; x < W_; ++x) {
          const std::size_t p = e_.index(x, y);
          if (!e_.edge[p] || owner_[p] >= 0) continue;
          const int nb = neighbours(x, y);
          if (nb == 0) continue;  // an isolated pixel
          if (pass == 0 && nb != 1) continue;
          start_chain(p, pass == 1);
        }
  }

  // Where each open end touches another chain (or its own, away from that end): the nearest
  // owned pixel within two pixels. Records a node there.
  void attach_ends() {
    struct Attach {
      int chain, end, target, index;
    };
    std::vector<Attach> attaches;
    for (int c = 0; c < int(raws_.size()); ++c) {
      const Raw& r = raws_[std::size_t(c)];
      if (r.closed) continue;
      for (int end = 0; end < 2; ++end) {
        const std::size_t p = end == 0 ? r.pixels.front() : r.pixels.back();
        const int x = int(p % std::size_t(W_)), y = int(p / std::size_t(W_));
        const int self = end == 0 ? 0 : int(r.pixels.size()) - 1;
        int best_target = -1, best_index = -1, best_d2 = 99;
        for (int dy = -2; dy <= 2; ++dy)
          for (int dx = -2; dx <= 2; ++dx) {
            const int qx = x + dx, qy = y + dy, d2 = dx * dx + dy * dy;
            if (d2 == 0 || d2 >= best_d2 || qx < 0 || qy < 0 || qx >= W_ || qy >= H_) continue;
            const std::size_t q = e_.index(qx, qy);
            const int t = owner_[q];
            if (t < 0) continue;
            if (t == c && std::abs(at_[q] - self) < 4) continue;  // its own end
            best_target = t, best_index = at_[q], best_d2 = d2;
          }
        if (best_target >= 0) attaches.push_back({c, end, best_target, best_index});
      }
    }
    // Split points per target chain: interior indices, clustered within 3 points; an index
    // within a point of an end is that end.
    std::vector<std::vector<int>> splits(raws_.size());
    for (const Attach& a : attaches) {
      const Raw& t = raws_[std::size_t(a.target)];
      const int last = int(t.pixels.size()) - 1;
      // A closed chain has no ends: it is split wherever it is touched.
      if (t.closed || (a.index > 1 && a.index < last - 1)) splits[std::size_t(a.target)].push_back(a.index);
    }
    for (auto& s : splits) {
      std::sort(s.begin(), s.end());
      std::vector<int> kept;
      for (int i : s)
        if (kept.empty() || i - kept.back() >= 3) kept.push_back(i);
      s = kept;
    }
    // A closed chain that others touch starts where the first of them does (so that its
    // closing point is a real node, not a joint between two of its own pieces); the indices
    // into it turn with it.
    rotation_.assign(raws_.size(), 0);
    turned_.assign(raws_.size(), false);
    for (std::size_t c = 0; c < raws_.size(); ++c) {
      Raw& r = raws_[c];
      if (!r.closed || splits[c].empty()) continue;
      const int s0 = splits[c].front(), n = int(r.pixels.size());
      std::rotate(r.pixels.begin(), r.pixels.begin() + s0, r.pixels.end());
      r.pixels.push_back(r.pixels.front());
      rotation_[c] = s0;
      turned_[c] = true;
      std::vector<int> turned;
      for (std::size_t k = 1; k < splits[c].size(); ++k) turned.push_back(splits[c][k] - s0);
      splits[c] = turned;
      (void)n;
      r.closed = false;  // an open chain now, both ends at that node
    }
    for (Attach& a : attaches) {
      const Raw& r = raws_[std::size_t(a.target)];
      if (turned_[std::size_t(a.target)]) {
        const int n = int(r.pixels.size()) - 1;  // without the repeated first pixel
        a.index = (a.index - rotation_[std::size_t(a.target)] + n) % n;
      }
    }
    // Each end's node: one per end slot of every piece, united through the attachments.
    pieces_.clear();
    piece_of_.assign(raws_.size(), {});
    for (std::size_t c = 0; c < raws_.size(); ++c) {
      const Raw& r = raws_[c];
      std::vector<int> cuts{0};
      for (int i : splits[c]) cuts.push_back(i);
      cuts.push_back(int(r.pixels.size()) - 1);
      int shared = -1;  // the node between consecutive pieces
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        Raw piece;
        piece.pixels.assign(r.pixels.begin() + cuts[k], r.pixels.begin() + cuts[k + 1] + 1);
        piece.closed = r.closed && cuts.size() == 2;
        piece.node[0] = k == 0 ? uf_.make() : shared;
        piece.node[1] = shared = uf_.make();
        piece_of_[c].push_back({cuts[k], int(pieces_.size())});
        pieces_.push_back(std::move(piece));
      }
      // A closed chain turned to start at a node: its first and last pieces meet there.
      if (turned_[c]) {
        const int first = piece_of_[c].front().second, last = piece_of_[c].back().second;
        uf_.unite(pieces_[std::size_t(first)].node[0], pieces_[std::size_t(last)].node[1]);
      }
    }
    for (const Attach& a : attaches) {
      const int mine = end_node(a.chain, a.end);
      uf_.unite(mine, node_at(a.target, a.index));
    }
  }

  ChainGraph finish(const ChainOptions& opt) {
    // Short pieces: dropped when an end is free, collapsed (their two nodes one) between nodes.
    std::vector<int> ends_at(uf_.parent.size(), 0);
    for (const Raw& p : pieces_)
      if (!p.closed) ++ends_at[std::size_t(uf_.find(p.node[0]))], ++ends_at[std::size_t(uf_.find(p.node[1]))];
    std::vector<bool> keep(pieces_.size(), true);
    for (std::size_t i = 0; i < pieces_.size(); ++i) {
      const Raw& p = pieces_[i];
      if (int(p.pixels.size()) >= opt.min_pixels) continue;
      keep[i] = false;
      const bool linked0 = ends_at[std::size_t(uf_.find(p.node[0]))] > 1;
      const bool linked1 = ends_at[std::size_t(uf_.find(p.node[1]))] > 1;
      if (linked0 && linked1) uf_.unite(p.node[0], p.node[1]);
    }
    // Node positions: the first position given to each class (the split pixel's, or a chain
    // end's own when nothing split there).
    ChainGraph g;
    std::vector<int> node_id(uf_.parent.size(), -1);
    std::vector<int> count(uf_.parent.size(), 0);
    for (std::size_t i = 0; i < pieces_.size(); ++i)
      if (keep[i] && !pieces_[i].closed)
        for (int end = 0; end < 2; ++end) ++count[std::size_t(uf_.find(pieces_[i].node[end]))];
    for (std::size_t i = 0; i < pieces_.size(); ++i) {
      if (!keep[i]) continue;
      const Raw& p = pieces_[i];
      EdgeChain ch;
      ch.closed = p.closed;
      ch.pixels = p.pixels;
      for (std::size_t q : p.pixels) ch.points.push_back(Vec2{e_.px[q], e_.py[q]});
      if (p.closed) {
        ch.points.push_back(ch.points.front());
        ch.pixels.push_back(ch.pixels.front());
      } else {
        for (int end = 0; end < 2; ++end) {
          const int root = uf_.find(p.node[end]);
          if (count[std::size_t(root)] < 2) continue;  // a free end
          if (node_id[std::size_t(root)] < 0) {
            node_id[std::size_t(root)] = int(g.nodes.size());
            g.nodes.push_back(end == 0 ? ch.points.front() : ch.points.back());
          }
          (end == 0 ? ch.start_node : ch.end_node) = node_id[std::size_t(root)];
        }
      }
      g.chains.push_back(std::move(ch));
    }
    // Ends at a node end exactly there (a chain that touched another gets one more point).
    for (EdgeChain& ch : g.chains) {
      if (ch.start_node >= 0) {
        const Vec2 n = g.nodes[std::size_t(ch.start_node)];
        if (distance(n, ch.points.front()) > 0.75) {
          ch.points.insert(ch.points.begin(), n);
          ch.pixels.insert(ch.pixels.begin(), ch.pixels.front());
        } else {
          ch.points.front() = n;
        }
      }
      if (ch.end_node >= 0) {
        const Vec2 n = g.nodes[std::size_t(ch.end_node)];
        if (distance(n, ch.points.back()) > 0.75) {
          ch.points.push_back(n);
          ch.pixels.push_back(ch.pixels.back());
        } else {
          ch.points.back() = n;
        }
      }
      smooth(ch, opt.smoothing_passes);
      for (std::size_t i = 1; i < ch.points.size(); ++i) ch.length += distance(ch.points[i - 1], ch.points[i]);
      for (std::size_t q : ch.pixels) {
        ch.mean_strength += e_.strength[q];
        ch.mean_lifetime += e_.lifetime[q];
      }
      ch.mean_strength /= double(ch.pixels.size());
      ch.mean_lifetime /= double(ch.pixels.size());
    }
    return g;
  }

 private:
  int neighbours(int x, int y) const {
    int n = 0;
    for (int k = 0; k < 8; ++k) n += is_edge(x + kDx[k], y + kDy[k]);
    return n;
  }
  bool is_edge(int x, int y) const {
    return x >= 0 && y >= 0 && x < W_ && y < H_ && e_.edge[e_.index(x, y)];
  }
  bool free_edge(int x, int y) const { return is_edge(x, y) && owner_[e_.index(x, y)] < 0; }

  void start_chain(std::size_t seed, bool both_ways) {
    const int id = int(raws_.size());
    raws_.emplace_back();
    std::vector<std::size_t> forward{seed};
    owner_[seed] = id;
    walk(forward, id, absorbed_forward_);
    std::vector<std::size_t> backward{seed};
    if (both_ways) walk(backward, id, absorbed_backward_);
    // The chain: the backward walk reversed, then the forward one (the seed once).
    const int b = int(backward.size()) - 1;
    Raw& r = raws_[std::size_t(id)];
    r.pixels.assign(backward.rbegin(), backward.rend() - 1);
    r.pixels.insert(r.pixels.end(), forward.begin(), forward.end());
    for (std::size_t i = 0; i < r.pixels.size(); ++i) at_[r.pixels[i]] = int(i);
    // Absorbed pixels sit beside the point the walk stood on.
    for (const auto& [q, i] : absorbed_forward_) at_[q] = i + b;
    for (const auto& [q, i] : absorbed_backward_) at_[q] = b - i;
    absorbed_forward_.clear();
    absorbed_backward_.clear();
    const std::size_t first = r.pixels.front(), last = r.pixels.back();
    const int dx = int(first % std::size_t(W_)) - int(last % std::size_t(W_));
    const int dy = int(first / std::size_t(W_)) - int(last / std::size_t(W_));
    r.closed = r.pixels.size() >= 8 && std::abs(dx) <= 1 && std::abs(dy) <= 1;
  }

  // Extends `path` (its last pixel is where the walk stands) while a free edge pixel is next
  // to it: the one that keeps the heading best (a 4-neighbour on a tie); free pixels next to
  // both the current and the next one (a staircase's corner) are absorbed.
  void walk(std::vector<std::size_t>& path, int id, std::vector<std::pair<std::size_t, int>>& absorbed) {
    double hx = 0, hy = 0;
    bool heading = false;
    for (;;) {
      const std::size_t cur = path.back();
      const int cx = int(cur % std::size_t(W_)), cy = int(cur / std::size_t(W_));
      int best = -1;
      double best_score = -1e9;
      for (int k = 0; k < 8; ++k) {
        const int qx = cx + kDx[k], qy = cy + kDy[k];
        if (!free_edge(qx, qy)) continue;
        const double len = k < 4 ? 1.0 : std::sqrt(2.0);
        const double score = (heading ? (kDx[k] * hx + kDy[k] * hy) / len : 0.0) + (k < 4 ? 0.01 : 0.0);
        if (score > best_score) best_score = score, best = k;
      }
      if (best < 0) return;
      const int nx = cx + kDx[best], ny = cy + kDy[best];
      for (int k = 0; k < 8; ++k) {
        const int rx = cx + kDx[k], ry = cy + kDy[k];
        if (k == best || !free_edge(rx, ry)) continue;
        if (std::abs(rx - nx) <= 1 && std::abs(ry - ny) <= 1) {
          const std::size_t r = e_.index(rx, ry);
          owner_[r] = id;
          absorbed.push_back({r, int(path.size()) - 1});
        }
      }
      const std::size_t next = e_.index(nx, ny);
      owner_[next] = id;
      path.push_back(next);
      // Heading: over the last four pixels, so that a staircase does not swing it.
      const std::size_t back = path[path.size() >= 5 ? path.size() - 5 : 0];
      const double dx = nx - int(back % std::size_t(W_)), dy = ny - int(back / std::size_t(W_));
      const double l = std::hypot(dx, dy);
      if (l > 0) hx = dx / l, hy = dy / l, heading = true;
    }
  }

  int end_node(int raw, int end) const {
    const auto& ps = piece_of_[std::size_t(raw)];
    return end == 0 ? pieces_[std::size_t(ps.front().second)].node[0] : pieces_[std::size_t(ps.back().second)].node[1];
  }
  // The node at point `index` of raw chain `raw`: an end of one of its pieces (a piece's
  // start when the index is where it was cut, else the nearer end of the piece holding it).
  int node_at(int raw, int index) const {
    const auto& ps = piece_of_[std::size_t(raw)];
    std::size_t k = 0;
    while (k + 1 < ps.size() && ps[k + 1].first <= index) ++k;
    const Raw& piece = pieces_[std::size_t(ps[k].second)];
    const int offset = index - ps[k].first;
    return offset <= int(piece.pixels.size()) / 2 ? piece.node[0] : piece.node[1];
  }

  void smooth(EdgeChain& ch, int passes) const {
    const std::size_t n = ch.points.size();
    if (n < 3) return;
    std::vector<Vec2> tmp(n);
    for (int pass = 0; pass < passes; ++pass) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!ch.closed && (i == 0 || i + 1 == n)) {
          tmp[i] = ch.points[i];
          continue;
        }
        // A closed chain's first and last points are one: its neighbours wrap around.
        const std::size_t prev = i == 0 ? n - 2 : i - 1;
        const std::size_t next = i + 1 == n ? 1 : i + 1;
        tmp[i] = 0.25 * ch.points[prev] + 0.5 * ch.points[i] + 0.25 * ch.points[next];
      }
      ch.points.swap(tmp);
    }
  }

  const EdgeMap& e_;
  const int W_, H_;
  std::vector<int> owner_;  // per pixel: its raw chain, −1
  std::vector<int> at_;     // per pixel: its index in that chain (absorbed: the point beside it)
  std::vector<std::pair<std::size_t, int>> absorbed_forward_, absorbed_backward_;  // (pixel, walk index)
  std::vector<Raw> raws_;
  std::vector<Raw> pieces_;
  std::vector<std::vector<std::pair<int, int>>> piece_of_;  // per raw chain: (first index, piece)
  std::vector<int> rotation_;  // per raw chain: the index it was turned to start at
  std::vector<bool> turned_;   // per raw chain: a closed chain turned to start at a node
  UnionFind uf_;
};

}  // namespace

ChainGraph link_edges(const EdgeMap& edges, const ChainOptions& options) {
  Linker linker(edges);
  linker.walk_all();
  linker.attach_ends();
  return linker.finish(options);
}

}  // namespace dcshape
