// SPDX-License-Identifier: BSD-3-Clause
// The `search` certificate: the complete search's proof log (docs/design/embedding.md), replayed in the manner of the
// proof logs of the Glasgow Subgraph Solver's papers (our own format, no_certificate.hpp). Written from the definition
// of embedding (thesis Def. 3) and the log's grammar alone, never from embedding/'s search.
//
// Why an accepted log proves no. The replay walks the logged search tree and keeps, at each node, a partial
// embedding: images h of some sub modules, the modules inside finished paths, and the path being routed. Every
// embedding (h*, P*) that extends the partial one at a branching node extends the partial one of some child, after
// the following replacements, each of which keeps an embedding an embedding because it only frees modules:
// - `place u`: h*(u) is free, compatible (functions ⊇, degree ≥), has deg(u) usable neighbours (the first modules
//   of u's deg(u) paths are distinct, free or the image at the other end), and lies in a free component touching
//   every placed neighbour's image (the path's interior is free). For a leaf u whose neighbour x is placed, the
//   path P*(x, u) runs from h(x) through free modules; moving u to the first compatible module on it and cutting
//   the path there gives an embedding whose image of u is reached from h(x) through free incompatible modules.
// - `route e`: P*(e) leaves the tip through a free neighbour w. Shortcutting P*(e) at every chord first makes it
//   chordless, so w touches no earlier module of the path; w reaches the target through free modules (the rest
//   of P*(e)). `finish e`: the tip is next to the target, so P*(e) can be cut to end there.
// So if every child's subtree is refuted, the node is; a `fail` leaf is refuted by its rule (an unplaced module
// without candidate; a placed module with fewer free neighbours than unplaced neighbours, which each need a
// distinct free first module; fewer free modules than unplaced sub modules). The root holds the empty partial
// embedding, which every embedding extends: an accepted log is a no.
//
// Canonical form. Every branching node lists exactly its candidates, each once; the log ends where the tree does.
// So dropping, repeating or changing a `to` or `via` value, or a step, is rejected.
//
// Cost: per node O(|M2| + |L2|) for the free components or distances, O(|M2|·d) for a placement's candidates, and
// a copy of the state (O(|M1| + |M2| + |L1|)) per child. Recursion depth: the tree's depth (≤ |M1| + |M2|).

#include <algorithm>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "certificate_rules.hpp"

namespace mrs::proofs::detail {
namespace {

constexpr int kFree = -1;
constexpr int kInside = -2;  // inside a path (finished, or the one being routed)

struct State {
  std::vector<int> image;           // sub -> super, or -1
  std::vector<int> owner;           // super -> sub (an image), kFree or kInside
  std::deque<std::size_t> pending;  // links of `from` still to route; the front one is being routed
  int from = -1;                    // the sub module whose links are routed
  std::vector<int> path;            // the front link's path so far, from h(from)
  std::size_t placed = 0;
  std::size_t free = 0;
};

using Kind = SearchStep::Kind;

class Replay {
 public:
  Replay(const Design& sub, const Design& super, const std::vector<SearchStep>& steps)
      : sub_(sub), super_(super), steps_(steps), n1_(sub.module_count()), n2_(super.module_count()) {
    adj1_.resize(n1_);
    adj2_.resize(n2_);
    for (const auto& l : sub.links()) {
      adj1_[l.a.index()].push_back(static_cast<int>(l.b.value));
      adj1_[l.b.index()].push_back(static_cast<int>(l.a.value));
    }
    for (const auto& l : super.links()) {
      adj2_[l.a.index()].push_back(static_cast<int>(l.b.value));
      adj2_[l.b.index()].push_back(static_cast<int>(l.a.value));
    }
    links_of_.resize(n1_);
    for (std::size_t e = 0; e < sub.links().size(); ++e) {
      links_of_[sub.links()[e].a.index()].push_back(e);
      links_of_[sub.links()[e].b.index()].push_back(e);
    }
    for (auto& l : links_of_) std::sort(l.begin(), l.end());
    label_.assign(n2_, -1);
  }

  CheckResult run() {
    State root;
    root.image.assign(n1_, kFree);
    root.owner.assign(n2_, kFree);
    root.free = n2_;
    if (!node(root)) return fail(why_);
    if (pos_ != steps_.size()) {
      return fail("search: the log goes on after its tree ends (step " + std::to_string(pos_) + ")");
    }
    return pass();
  }

 private:
  bool reject(std::string why) {
    why_ = "search: step " + std::to_string(pos_ == 0 ? 0 : pos_ - 1) + ": " + std::move(why);
    return false;
  }

  bool adjacent2(int a, int b) const {
    const auto& n = adj2_[static_cast<std::size_t>(a)];
    return std::find(n.begin(), n.end(), b) != n.end();
  }
  bool adjacent1(std::size_t a, int b) const {
    const auto& n = adj1_[a];
    return std::find(n.begin(), n.end(), b) != n.end();
  }
  bool fits(std::size_t u, std::size_t v) const {
    return compatible(sub_, ModuleId{static_cast<std::uint32_t>(u)}, super_, ModuleId{static_cast<std::uint32_t>(v)});
  }
  int other_end(std::size_t e, int u) const {
    const auto& l = sub_.links()[e];
    return static_cast<int>(l.a.value) == u ? static_cast<int>(l.b.value) : static_cast<int>(l.a.value);
  }

  // Labels the components of the free modules (label_), by breadth-first search.
  void label_free(const State& s) {
    std::fill(label_.begin(), label_.end(), -1);
    int next = 0;
    std::vector<int> queue;
    for (std::size_t v = 0; v < n2_; ++v) {
      if (s.owner[v] != kFree || label_[v] >= 0) continue;
      label_[v] = next;
      queue.assign(1, static_cast<int>(v));
      for (std::size_t h = 0; h < queue.size(); ++h) {
        for (const int w : adj2_[static_cast<std::size_t>(queue[h])]) {
          if (s.owner[static_cast<std::size_t>(w)] == kFree && label_[static_cast<std::size_t>(w)] < 0) {
            label_[static_cast<std::size_t>(w)] = next;
            queue.push_back(w);
          }
        }
      }
      ++next;
    }
  }

  // v as an image of the unplaced u (free components labelled).
  bool candidate(const State& s, std::size_t u, std::size_t v) const {
    if (s.owner[v] != kFree || !fits(u, v)) return false;
    std::size_t usable = 0;
    for (const int w : adj2_[v]) {
      const int o = s.owner[static_cast<std::size_t>(w)];
      if (o == kFree || (o >= 0 && adjacent1(u, o))) ++usable;
    }
    if (usable < adj1_[u].size()) return false;
    for (const int x : adj1_[u]) {
      const int hx = s.image[static_cast<std::size_t>(x)];
      if (hx < 0) continue;
      bool touches = false;
      for (const int w : adj2_[static_cast<std::size_t>(hx)])
        touches = touches || label_[static_cast<std::size_t>(w)] == label_[v];
      if (!touches) return false;
    }
    return true;
  }

  // Every candidate of u; with `leaf_rule`, a leaf with a placed neighbour keeps only those reached from that
  // neighbour's image through free incompatible modules.
  std::vector<char> candidates(const State& s, std::size_t u, bool leaf_rule) {
    label_free(s);
    std::vector<char> in(n2_, 0);
    if (leaf_rule && adj1_[u].size() == 1 && s.image[static_cast<std::size_t>(adj1_[u][0])] >= 0) {
      const int anchor = s.image[static_cast<std::size_t>(adj1_[u][0])];
      std::vector<char> seen(n2_, 0);
      std::vector<int> queue{anchor};
      seen[static_cast<std::size_t>(anchor)] = 1;
      for (std::size_t h = 0; h < queue.size(); ++h) {
        for (const int w : adj2_[static_cast<std::size_t>(queue[h])]) {
          const auto wi = static_cast<std::size_t>(w);
          if (seen[wi] || s.owner[wi] != kFree) continue;
          seen[wi] = 1;
          if (fits(u, wi)) {
            in[wi] = candidate(s, u, wi) ? 1 : 0;
          } else {
            queue.push_back(w);
          }
        }
      }
      return in;
    }
    for (std::size_t v = 0; v < n2_; ++v) in[v] = candidate(s, u, v) ? 1 : 0;
    return in;
  }

  const SearchStep* next() {
    if (pos_ >= steps_.size()) {
      why_ = "search: the log ends inside its tree (after step " + std::to_string(steps_.size()) + ")";
      return nullptr;
    }
    return &steps_[pos_++];
  }

  bool sub_module(std::uint32_t u) {
    if (u < n1_) return true;
    return reject("sub module index " + std::to_string(u) + " is not in the sub-design");
  }

  // Starts the next pending link's path, if any.
  static void start_path(State& s) {
    s.path.clear();
    if (!s.pending.empty()) s.path.push_back(s.image[static_cast<std::size_t>(s.from)]);
  }

  bool node(State& s) {
    const SearchStep* step = next();
    if (step == nullptr) return false;
    if (!s.pending.empty()) return routing(s, *step);
    if (s.placed == n1_) {
      return reject("every sub module is placed and every link routed: this branch is an embedding, not a refutation");
    }
    switch (step->kind) {
      case Kind::fail_count:
        if (n1_ - s.placed <= s.free) {
          return reject("fail count: " + std::to_string(n1_ - s.placed) + " unplaced sub modules and " +
                        std::to_string(s.free) + " free super modules");
        }
        return true;
      case Kind::fail_exits: {
        if (!sub_module(step->value)) return false;
        const std::size_t u = step->value;
        if (s.image[u] < 0)
          return reject("fail exits: sub module " + name(sub_, ModuleId{step->value}) + " is not placed");
        std::size_t unplaced = 0;
        for (const int x : adj1_[u]) unplaced += s.image[static_cast<std::size_t>(x)] < 0 ? 1 : 0;
        std::size_t exits = 0;
        for (const int w : adj2_[static_cast<std::size_t>(s.image[u])])
          exits += s.owner[static_cast<std::size_t>(w)] == kFree ? 1 : 0;
        if (exits >= unplaced) {
          return reject("fail exits: the image of " + name(sub_, ModuleId{step->value}) + " has " +
                        std::to_string(exits) + " free neighbours for " + std::to_string(unplaced) +
                        " unplaced neighbours");
        }
        return true;
      }
      case Kind::fail_empty: {
        if (!sub_module(step->value)) return false;
        const std::size_t u = step->value;
        if (s.image[u] >= 0)
          return reject("fail empty: sub module " + name(sub_, ModuleId{step->value}) + " is placed");
        const std::vector<char> in = candidates(s, u, false);
        const auto v = std::find(in.begin(), in.end(), 1);
        if (v != in.end()) {
          return reject("fail empty: sub module " + name(sub_, ModuleId{step->value}) + " can still go to " +
                        name(super_, ModuleId{static_cast<std::uint32_t>(v - in.begin())}));
        }
        return true;
      }
      case Kind::place:
        return placement(s, step->value);
      default:
        return reject("expected place or fail with no path being routed");
    }
  }

  bool placement(const State& s, std::uint32_t uid) {
    if (!sub_module(uid)) return false;
    const std::size_t u = uid;
    if (s.image[u] >= 0) return reject("place: sub module " + name(sub_, ModuleId{uid}) + " is already placed");
    std::vector<char> in = candidates(s, u, true);
    std::size_t left = static_cast<std::size_t>(std::count(in.begin(), in.end(), 1));
    for (;;) {
      const SearchStep* step = next();
      if (step == nullptr) return false;
      if (step->kind == Kind::done) break;
      if (step->kind != Kind::to) return reject("place " + name(sub_, ModuleId{uid}) + ": expected to or done");
      if (step->value >= n2_ || in[step->value] != 1) {
        return reject("place " + name(sub_, ModuleId{uid}) + ": " +
                      (step->value >= n2_
                           ? "super module index " + std::to_string(step->value) + " is not in the super-design"
                           : name(super_, ModuleId{step->value}) + " is not a candidate, or is tried twice"));
      }
      in[step->value] = 2;
      --left;
      State child = s;
      child.image[u] = static_cast<int>(step->value);
      child.owner[step->value] = static_cast<int>(u);
      ++child.placed;
      --child.free;
      for (const std::size_t e : links_of_[u]) {
        if (child.image[static_cast<std::size_t>(other_end(e, static_cast<int>(u)))] >= 0) child.pending.push_back(e);
      }
      child.from = static_cast<int>(u);
      start_path(child);
      if (!node(child)) return false;
    }
    if (left > 0) {
      for (std::size_t v = 0; v < n2_; ++v) {
        if (in[v] == 1) {
          return reject("place " + name(sub_, ModuleId{uid}) + ": candidate " +
                        name(super_, ModuleId{static_cast<std::uint32_t>(v)}) + " is never tried");
        }
      }
    }
    return true;
  }

  bool routing(State& s, const SearchStep& step) {
    const std::size_t e = s.pending.front();
    const int tip = s.path.back();
    const int target = s.image[static_cast<std::size_t>(other_end(e, s.from))];
    const std::string link = "link " + std::to_string(e);
    if ((step.kind != Kind::finish && step.kind != Kind::route) || step.value != e) {
      return reject("expected finish or route of " + link + ", the one being routed");
    }
    if (step.kind == Kind::finish) {
      if (!adjacent2(tip, target)) return reject("finish " + link + ": its tip is not next to the target");
      s.pending.pop_front();
      start_path(s);
      return node(s);
    }
    if (adjacent2(tip, target)) return reject("route " + link + ": its tip is next to the target, so it must finish");
    // Free modules that reach the target through free modules.
    std::vector<char> reaches(n2_, 0);
    std::vector<int> queue{target};
    for (std::size_t h = 0; h < queue.size(); ++h) {
      for (const int w : adj2_[static_cast<std::size_t>(queue[h])]) {
        if (s.owner[static_cast<std::size_t>(w)] == kFree && !reaches[static_cast<std::size_t>(w)]) {
          reaches[static_cast<std::size_t>(w)] = 1;
          queue.push_back(w);
        }
      }
    }
    std::vector<char> in(n2_, 0);
    std::size_t left = 0;
    for (const int w : adj2_[static_cast<std::size_t>(tip)]) {
      if (s.owner[static_cast<std::size_t>(w)] != kFree || !reaches[static_cast<std::size_t>(w)] ||
          in[static_cast<std::size_t>(w)])
        continue;
      bool chord = false;
      for (std::size_t k = 0; k + 1 < s.path.size() && !chord; ++k) chord = adjacent2(w, s.path[k]);
      if (chord) continue;
      in[static_cast<std::size_t>(w)] = 1;
      ++left;
    }
    for (;;) {
      const SearchStep* next_step = next();
      if (next_step == nullptr) return false;
      if (next_step->kind == Kind::done) break;
      if (next_step->kind != Kind::via) return reject("route " + link + ": expected via or done");
      const std::uint32_t w = next_step->value;
      if (w >= n2_ || in[w] != 1) {
        return reject("route " + link + ": " +
                      (w >= n2_ ? "super module index " + std::to_string(w) + " is not in the super-design"
                                : name(super_, ModuleId{w}) + " is not an extension of the path, or is tried twice"));
      }
      in[w] = 2;
      --left;
      State child = s;
      child.owner[w] = kInside;
      --child.free;
      child.path.push_back(static_cast<int>(w));
      if (!node(child)) return false;
    }
    if (left > 0) return reject("route " + link + ": an extension of the path is never tried");
    return true;
  }

  const Design& sub_;
  const Design& super_;
  const std::vector<SearchStep>& steps_;
  std::size_t n1_;
  std::size_t n2_;
  std::vector<std::vector<int>> adj1_;
  std::vector<std::vector<int>> adj2_;
  std::vector<std::vector<std::size_t>> links_of_;
  std::vector<int> label_;
  std::size_t pos_ = 0;
  std::string why_;
};

}  // namespace

CheckResult replay_search_log(const Design& sub, const Design& super, const SearchCertificate& c) {
  if (sub.module_count() == 0) return fail("search: the empty sub-design embeds everywhere");
  return Replay(sub, super, c.steps).run();
}

}  // namespace mrs::proofs::detail
