#include "src/c2m/aabb_tree.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "src/util/parallel.h"
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace bench {
namespace {
constexpr int kW = AabbTree::kWidth;
constexpr float kInfF = std::numeric_limits<float>::infinity();
// A node's child that is a node of the query's start (AabbTree::Start::nodes), not of the tree.
constexpr int kLocalNode = -1;

// Four floats in one vector register (GCC/Clang vector extension: SSE on x86-64, NEON on ARM).
typedef float F4 __attribute__((vector_size(16)));

F4 load(const float* x) {
  F4 v;
  __builtin_memcpy(&v, x, sizeof v);
  return v;
}
F4 splat(float x) { return F4{x, x, x, x}; }
F4 max4(F4 a, F4 b) { return a > b ? a : b; }
// Bit l set where x[l] <= limit.
unsigned within(F4 x, float limit) {
  const auto m = x <= splat(limit);  // lanes of all ones or zeros
#if defined(__SSE__)
  return static_cast<unsigned>(_mm_movemask_ps(reinterpret_cast<__m128>(m)));
#else
  return (static_cast<unsigned>(m[0]) & 1u) | (static_cast<unsigned>(m[1]) & 2u) | (static_cast<unsigned>(m[2]) & 4u) |
         (static_cast<unsigned>(m[3]) & 8u);
#endif
}

// A square distance computed in floats exceeds the exact one by less than 6 roundings of 2^-24
// each (three differences, their squares, two sums): scaled by this, it is a lower bound.
constexpr float kShrink = 1.0f - 4e-6f;

// The float nearest to x on the low (high) side: a float box contains the double box.
float floatDown(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -kInfF);
  return f;
}
float floatUp(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, kInfF);
  return f;
}

// [first, last) reordered so that the elements for which `pred` holds come first; returns the end
// of those. Without a branch an element: on centroids the predicate is a coin flip, which a branch
// would mispredict half the time (the tree's build spent most of its time there).
template <class T, class Pred>
T* partitionFlat(T* first, T* last, Pred pred) {
  T* i = first;
  for (T* j = first; j < last; ++j) {
    const T x = *j;
    const bool s = pred(x);
    *j = *i;
    *i = x;
    i += s;
  }
  return i;
}

// As std::nth_element by key(x) (a float), with partitionFlat: the pivot a median of three, the
// elements equal to it set apart (exact ties are common: lattice meshes). After twice log2(n)
// rounds (an unlucky pivot sequence) or on a key that does not compare, std::nth_element finishes.
template <class T, class Key>
void selectNth(T* first, T* nth, T* last, Key key) {
  auto less = [&](const T& x, const T& y) { return key(x) < key(y); };
  for (int rounds = 2 * (64 - __builtin_clzll(static_cast<unsigned long long>(last - first) | 1)); last - first > 4; --rounds) {
    if (rounds == 0) return std::nth_element(first, nth, last, less);
    const float a = key(*first), b = key(first[(last - first) / 2]), c = key(last[-1]);
    const float pivot = std::max(std::min(a, b), std::min(std::max(a, b), c));
    T* lt = partitionFlat(first, last, [&](const T& x) { return key(x) < pivot; });
    if (nth < lt) {
      last = lt;
      continue;
    }
    T* le = partitionFlat(lt, last, [&](const T& x) { return key(x) <= pivot; });
    if (le == lt) return std::nth_element(first, nth, last, less);  // nothing equals the pivot: NaN
    if (nth < le) return;
    first = le;
  }
  for (T* i = first + 1; i < last; ++i)  // insertion sort of the last few
    for (T* j = i; j > first && key(j[0]) < key(j[-1]); --j) std::swap(j[0], j[-1]);
}

// Lower bounds of the square distances from (px, py, pz) to four boxes.
F4 boxDistance2(F4 px, F4 py, F4 pz, const float (*lo)[kW], const float (*hi)[kW]) {
  const F4 zero = splat(0.0f);
  const F4 dx = max4(max4(load(lo[0]) - px, px - load(hi[0])), zero);
  const F4 dy = max4(max4(load(lo[1]) - py, py - load(hi[1])), zero);
  const F4 dz = max4(max4(load(lo[2]) - pz, pz - load(hi[2])), zero);
  return (dx * dx + dy * dy + dz * dz) * splat(kShrink);
}

// The search threshold in float: a box or triangle whose bound from the float point exceeds it is
// farther from p than the best. `slack`: |p - pf|, the rounding of the point to float (0 when the
// point was a float, as a cloud's are).
float threshold(double best2, double slack) {
  if (slack == 0) return floatUp(best2);
  const double r = std::sqrt(best2) + slack;
  return floatUp(r * r);
}
}  // namespace

AabbTree::AabbTree(const std::vector<Eigen::Vector3d>& v, const std::vector<std::array<int, 3>>& t) {
  // The topology is built top down as a binary tree on one small contiguous array of centroids
  // (floats: they only choose the splits), permuted in place, each range split at a median rounded
  // to a multiple of kW so that every leaf is one block; the triangles are then stored once, in
  // leaf order, the binary boxes filled in bottom up, and the binary tree collapsed into kW-wide
  // nodes (a node's children are its binary grandchildren).
  struct Item {
    float centroid[3];
    int tri;
  };
  auto corner = [&](std::size_t i, int k) -> const Eigen::Vector3d& { return v[static_cast<std::size_t>(t[i][static_cast<std::size_t>(k)])]; };
  auto faceNormal = [&](std::size_t i) { return Eigen::Vector3d((corner(i, 1) - corner(i, 0)).cross(corner(i, 2) - corner(i, 0))); };
  std::vector<Item> items;
  items.reserve(t.size());
  double area2 = 0;  // twice the mesh's area
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double a2 = faceNormal(i).norm();
    if (!(a2 > 1e-14)) {  // zero-area (or NaN) triangles have no normal and no surface
      ++degenerate_;
      continue;
    }
    area2 += a2;
    const Eigen::Vector3d c = (corner(i, 0) + corner(i, 1) + corner(i, 2)) / 3.0;
    items.push_back({{static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())}, static_cast<int>(i)});
  }
  const int n_tris = static_cast<int>(items.size());
  slot_.assign(t.size(), -1);
  if (n_tris == 0) return;
  typical_edge_ = std::sqrt(area2 / n_tris);

  struct Binary {                // a binary node: its two children
    int index[2]{}, count[2]{};  // count > 0: a leaf range (first triangle, count); else an inner node
    float lo[2][3]{}, hi[2][3]{};
  };
  std::vector<Binary> bin;
  if (n_tris > kW) {
    struct Job {
      int node, first, count;
    };
    bin.reserve(static_cast<std::size_t>(n_tris / 2 + 2));
    bin.emplace_back();
    std::vector<Job> stack = {{0, 0, n_tris}};
    while (!stack.empty()) {
      const Job j = stack.back();
      stack.pop_back();
      const auto begin = items.begin() + j.first, end = begin + j.count;
      auto centroid4 = [](const Item& x) {  // an item is one vector (its last lane the index, unused)
        F4 c;
        static_assert(sizeof(Item) == sizeof(F4), "an item is one vector");
        __builtin_memcpy(&c, &x, sizeof c);
        return c;
      };
      F4 lo4 = centroid4(*begin), hi4 = lo4;
      for (auto it = begin + 1; it != end; ++it) {
        const F4 c = centroid4(*it);
        lo4 = c < lo4 ? c : lo4;
        hi4 = max4(hi4, c);
      }
      const float clo[3] = {lo4[0], lo4[1], lo4[2]}, chi[3] = {hi4[0], hi4[1], hi4[2]};
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
      // The median, rounded up to a multiple of kW (j.first is one): both sides non-empty as count > kW.
      const int mid = j.first + (j.count / 2 + kW - 1) / kW * kW;
      // Selected by bins first: a histogram of the centroids along the axis finds the bin the median
      // falls in, one partition puts the bins below it first and those above it last, and only that
      // bin's items are then ordered around the median (nth_element on all is twice as slow here).
      auto key = [axis](const Item& x) { return x.centroid[axis]; };
      Item* const b0 = &*begin;
      Item* const nth = items.data() + mid;
      if (j.count < 2048) {
        selectNth(b0, nth, b0 + j.count, key);
      } else {
        constexpr int kBins = 256;
        const float base = clo[axis], width = chi[axis] - clo[axis];
        const float inv = width > 0 ? kBins / width : 0.0f;
        auto binOf = [&](const Item& x) {  // monotone in the centroid; never a cast out of range
          const float f = (x.centroid[axis] - base) * inv;
          return f >= kBins - 1 ? kBins - 1 : f > 0 ? static_cast<int>(f) : 0;
        };
        int hist[kBins] = {};
        for (auto it = begin; it != end; ++it) ++hist[binOf(*it)];
        int b = 0, below = 0;
        while (below + hist[b] <= mid - j.first) below += hist[b++];
        Item* low = partitionFlat(b0, b0 + j.count, [&](const Item& x) { return binOf(x) < b; });
        Item* high = partitionFlat(low, b0 + j.count, [&](const Item& x) { return binOf(x) == b; });
        selectNth(low, nth, high, key);
      }
      const int range[2][2] = {{j.first, mid - j.first}, {mid, j.first + j.count - mid}};
      for (int c = 0; c < 2; ++c) {
        if (range[c][1] <= kW) {
          bin[static_cast<std::size_t>(j.node)].index[c] = range[c][0];
          bin[static_cast<std::size_t>(j.node)].count[c] = range[c][1];
        } else {
          const int child = static_cast<int>(bin.size());
          bin[static_cast<std::size_t>(j.node)].index[c] = child;
          bin[static_cast<std::size_t>(j.node)].count[c] = 0;
          bin.emplace_back();
          stack.push_back({child, range[c][0], range[c][1]});
        }
      }
    }
  }
  verts_ = v;
  tris_.reserve(items.size());
  for (const Item& it : items) {
    const std::size_t i = static_cast<std::size_t>(it.tri);
    tris_.push_back({{t[i][0], t[i][1], t[i][2]}, it.tri});
  }
  std::vector<Item>().swap(items);
  for (std::size_t k = 0; k < tris_.size(); ++k) slot_[static_cast<std::size_t>(tris_[k].id)] = static_cast<int>(k);

  // The blocks: each triangle's plane and edge side planes, as floats. Formed on two threads (the
  // array left uninitialised, so that each thread also takes the first touch of its pages), each
  // block in place and written once; an empty lane (the last block's) outside its side planes by
  // infinity, never a candidate.
  n_blocks_ = (tris_.size() + kW - 1) / kW;
  blocks_.reset(new Block[n_blocks_]);
  parallelForBlocks(n_blocks_, 2, 1024, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t bi = b0; bi < b1; ++bi) {
      Block b;
      for (int l = 0; l < kW; ++l) {
        for (int k = 0; k < 3; ++k) {
          b.n[k][l] = 0;
          for (int e = 0; e < 3; ++e) b.m[e][k][l] = 0;
          b.moff[k][l] = -kInfF;
        }
        b.offset[l] = b.scale[l] = 0;
      }
      for (std::size_t l = 0; l < static_cast<std::size_t>(kW) && kW * bi + l < tris_.size(); ++l) {
        const Tri& tr = tris_[kW * bi + l];
        const Eigen::Vector3d n = normalOf(tr);
        const Eigen::Vector3d* corner3[3] = {&vertex(tr, 0), &vertex(tr, 1), &vertex(tr, 2)};
        for (int c = 0; c < 3; ++c) b.n[c][l] = static_cast<float>(n[c]);
        b.offset[l] = static_cast<float>(Eigen::Vector3d(b.n[0][l], b.n[1][l], b.n[2][l]).dot(*corner3[0]));
        double scale = 0;
        for (int e = 0; e < 3; ++e) {
          const Eigen::Vector3d& from = *corner3[e];
          const Eigen::Vector3d m = (*corner3[(e + 1) % 3] - from).cross(n).normalized();  // outward for counter-clockwise corners about n
          for (int c = 0; c < 3; ++c) b.m[e][c][l] = static_cast<float>(m[c]);
          b.moff[e][l] = static_cast<float>(Eigen::Vector3d(b.m[e][0][l], b.m[e][1][l], b.m[e][2][l]).dot(from));
          scale = std::max(scale, from.lpNorm<1>());
        }
        b.scale[l] = floatUp(scale);
      }
      blocks_[bi] = b;
    }
  });

  // Binary boxes, bottom up (a child node always comes after its parent).
  auto rangeBox = [&](int first, int count, float* lo, float* hi) {
    Eigen::Vector3d l = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), h = -l;
    for (int k = first; k < first + count; ++k) {
      const Tri& tr = tris_[static_cast<std::size_t>(k)];
      for (int c = 0; c < 3; ++c) {
        l = l.cwiseMin(vertex(tr, c));
        h = h.cwiseMax(vertex(tr, c));
      }
    }
    for (int k = 0; k < 3; ++k) {
      lo[k] = floatDown(l[k]);
      hi[k] = floatUp(h[k]);
    }
  };
  for (std::size_t i = bin.size(); i-- > 0;) {
    Binary& node = bin[i];
    for (int c = 0; c < 2; ++c) {
      if (node.count[c] > 0) {
        rangeBox(node.index[c], node.count[c], node.lo[c], node.hi[c]);
      } else {
        const Binary& child = bin[static_cast<std::size_t>(node.index[c])];
        for (int k = 0; k < 3; ++k) {  // already rounded outward
          node.lo[c][k] = std::min(child.lo[0][k], child.lo[1][k]);
          node.hi[c][k] = std::max(child.hi[0][k], child.hi[1][k]);
        }
      }
    }
  }

  // Collapsed into kW-wide nodes. A slot: a leaf (block, count) or a binary inner node, whose own
  // wide node follows.
  struct Slot {
    const float *lo, *hi;
    int index, count;
  };
  nodes_.reserve(bin.size() + 1);  // a wide node per binary inner node at most: never regrown
  nodes_.push_back(emptyNode());
  if (bin.empty()) {  // the whole mesh is one leaf
    float lo[3], hi[3];
    rangeBox(0, n_tris, lo, hi);
    for (int k = 0; k < 3; ++k) {
      nodes_[0].lo[k][0] = lo[k];
      nodes_[0].hi[k][0] = hi[k];
    }
    nodes_[0].count[0] = n_tris;
    return;
  }
  struct Job {
    int binary, node;
  };
  std::vector<Job> stack = {{0, 0}};
  while (!stack.empty()) {
    const Job j = stack.back();
    stack.pop_back();
    Slot slots[kW];
    int used = 0;
    const Binary& b = bin[static_cast<std::size_t>(j.binary)];
    for (int c = 0; c < 2; ++c) {
      if (b.count[c] > 0) {
        slots[used++] = {b.lo[c], b.hi[c], b.index[c], b.count[c]};
        continue;
      }
      const Binary& g = bin[static_cast<std::size_t>(b.index[c])];
      for (int cc = 0; cc < 2; ++cc) slots[used++] = {g.lo[cc], g.hi[cc], g.index[cc], g.count[cc]};
    }
    for (int s = 0; s < used; ++s) {
      const Slot& sl = slots[s];
      int index;
      if (sl.count > 0) {
        index = sl.index / kW;  // leaf ranges start at multiples of kW: one block each
      } else {
        index = static_cast<int>(nodes_.size());
        nodes_.push_back(emptyNode());
        stack.push_back({sl.index, index});
      }
      Node& n = nodes_[static_cast<std::size_t>(j.node)];
      for (int k = 0; k < 3; ++k) {
        n.lo[k][s] = sl.lo[k];
        n.hi[k][s] = sl.hi[k];
      }
      n.index[s] = index;
      n.count[s] = sl.count;
    }
  }
}

AabbTree::Node AabbTree::emptyNode() {
  Node n;
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < kW; ++l) {
      n.lo[k][l] = kInfF;
      n.hi[k][l] = -kInfF;
    }
  for (int l = 0; l < kW; ++l) n.index[l] = n.count[l] = 0;
  return n;
}

AabbTree::Start AabbTree::start(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
  Start s;
  for (int k = 0; k < 3; ++k) {
    s.lo[k] = lo[k];
    s.hi[k] = hi[k];
  }
  if (nodes_.empty()) return s;
  float blo[3], bhi[3];  // rounded outward: every float box that meets the region meets this
  for (int k = 0; k < 3; ++k) {
    blo[k] = floatDown(lo[k]);
    bhi[k] = floatUp(hi[k]);
  }
  struct Entry {
    float lo[3], hi[3];
    int index, count;
  };
  constexpr int kS = kStartWidth;
  Entry cut[kS], grown[kS + kW];
  // The children of node `nd` whose boxes meet the region, into `out` while they fit (-1: more).
  const F4 lo4[3] = {splat(blo[0]), splat(blo[1]), splat(blo[2])}, hi4[3] = {splat(bhi[0]), splat(bhi[1]), splat(bhi[2])};
  auto meeting = [&](const Node& nd, Entry* out, int room) {
    const auto meets = (load(nd.lo[0]) <= hi4[0]) & (load(nd.hi[0]) >= lo4[0]) & (load(nd.lo[1]) <= hi4[1]) & (load(nd.hi[1]) >= lo4[1]) &
                       (load(nd.lo[2]) <= hi4[2]) & (load(nd.hi[2]) >= lo4[2]);
    int m = 0;
    for (int l = 0; l < kW; ++l) {
      if (!meets[l]) continue;
      if (m == room) return -1;
      out[m++] = {{nd.lo[0][l], nd.lo[1][l], nd.lo[2][l]}, {nd.hi[0][l], nd.hi[1][l], nd.hi[2][l]}, nd.index[l], nd.count[l]};
    }
    return m;
  };
  int n_cut = meeting(nodes_[0], cut, kW);
  // Deeper while the subtrees that meet the region still fit: an inner entry replaced, in its
  // place, by its children that meet the region (siblings stay side by side), which are looked at
  // next; an entry that cannot be replaced stays.
  for (int e = 0; e < n_cut;) {
    const int m = cut[e].count > 0 ? -1 : meeting(nodes_[static_cast<std::size_t>(cut[e].index)], grown, std::min(kW, kS - n_cut + 1));
    if (m < 0) {
      ++e;
      continue;
    }
    std::copy(cut + e + 1, cut + n_cut, grown + m);  // the entries after it, after its children
    std::copy(grown, grown + m + (n_cut - e - 1), cut + e);
    n_cut += m - 1;
    s.useful = true;
  }
  // nodes[0]'s children: groups of kW consecutive subtrees (one group: nodes[0] holds them).
  auto put = [](Node& n, int l, const float* lo, const float* hi, int index, int count) {
    for (int k = 0; k < 3; ++k) {
      n.lo[k][l] = std::min(n.lo[k][l], lo[k]);
      n.hi[k][l] = std::max(n.hi[k][l], hi[k]);
    }
    n.index[l] = index;
    n.count[l] = count;
  };
  s.nodes[0] = emptyNode();
  if (n_cut <= kW) {
    for (int e = 0; e < n_cut; ++e) put(s.nodes[0], e, cut[e].lo, cut[e].hi, cut[e].index, cut[e].count);
    return s;
  }
  for (int e = 0; e < n_cut; ++e) {
    const int g = e / kW, l = e % kW;
    if (l == 0) s.nodes[1 + g] = emptyNode();
    put(s.nodes[1 + g], l, cut[e].lo, cut[e].hi, cut[e].index, cut[e].count);
    put(s.nodes[0], g, cut[e].lo, cut[e].hi, 1 + g, kLocalNode);  // the group's box: its subtrees' union
  }
  return s;
}

// One point's search: its best triangle so far and the float threshold that prunes against it.
struct AabbTree::Query {
  Query(const AabbTree& tree, const Eigen::Vector3d& point, double max_distance, int hint)
      : t(tree),
        p(point),
        best2(std::isfinite(max_distance) ? max_distance * max_distance : std::numeric_limits<double>::infinity()),
        fx(static_cast<float>(p.x())),
        fy(static_cast<float>(p.y())),
        fz(static_cast<float>(p.z())),
        slack(std::hypot(p.x() - static_cast<double>(fx), p.y() - static_cast<double>(fy), p.z() - static_cast<double>(fz))),
        pscale(std::abs(fx) + std::abs(fy) + std::abs(fz)) {
    if (hint >= 0 && static_cast<std::size_t>(hint) < t.slot_.size() && t.slot_[static_cast<std::size_t>(hint)] >= 0) {
      skip = t.slot_[static_cast<std::size_t>(hint)];
      consider(skip);
    }
    limit = threshold(best2, slack);
  }
  // The exact distance to triangle k (in leaf order); ties go to the lower input index.
  void consider(int k) {
    const Tri& tr = t.tris_[static_cast<std::size_t>(k)];
    const ClosestPoint c = closestPointOnTriangle(p, t.vertex(tr, 0), t.vertex(tr, 1), t.vertex(tr, 2));
    if (c.distance2 < best2 || (c.distance2 == best2 && best.triangle >= 0 && tr.id < best.triangle)) {
      best2 = c.distance2;
      best.triangle = tr.id;
      best.point = c.point;
      best.region = c.region;
      limit = threshold(best2, slack);
    }
  }
  // A leaf: lower bounds of the distances to its triangles (from each one's plane and edge side
  // planes, less the float computation's rounding), the exact distance where the bound does not
  // exceed the best.
  void testBlock(int block, int count) {
    const Block& b = t.blocks_[static_cast<std::size_t>(block)];
    const F4 px = splat(fx), py = splat(fy), pz = splat(fz), zero = splat(0.0f);
    // Each plane's computed distance is within `margin` of the exact one's (float normals of unit
    // length to 2^-24, the products and sums rounded: about 10 roundings of |p| + |corner|).
    const F4 margin = (splat(pscale) + load(b.scale)) * splat(2e-6f) + splat(1e-30f);
    const F4 dot = load(b.n[0]) * px + load(b.n[1]) * py + load(b.n[2]) * pz - load(b.offset);
    const F4 plane = max4(max4(dot, -dot) - margin, zero);
    F4 side = zero;
    for (int e = 0; e < 3; ++e) side = max4(side, load(b.m[e][0]) * px + load(b.m[e][1]) * py + load(b.m[e][2]) * pz - load(b.moff[e]) - margin);
    const F4 bound = (plane * plane + side * side) * splat(kShrink);
    const int first = block * kW;
    for (unsigned mask = within(bound, limit) & ((1u << count) - 1); mask; mask &= mask - 1) {
      const int k = first + __builtin_ctz(mask);
      if (k != skip && bound[k - first] <= limit) consider(k);  // the limit may have shrunk meanwhile
    }
  }
  // Depth-first over the nodes, nearest child first; an entry is skipped when its box is farther
  // than the best. The tree is balanced (median splits), so its depth is about log4(n / kW) and
  // 128 stack entries suffice.
  // `local`: the start's nodes (children marked kLocalNode), the walk beginning at local[0]; null:
  // from the root.
  void walk(const Node* local) {
    struct Entry {
      float d2;
      int index, count;  // count > 0: a leaf's block; else an inner node
    };
    Entry stack[128];
    int top = 0;
    const F4 px = splat(fx), py = splat(fy), pz = splat(fz);
    // The entry in hand is not pushed: most nodes have one child within the limit, taken at once.
    int index = 0, count = local ? kLocalNode : 0;
    for (;;) {
      if (count > 0) {
        testBlock(index, count);
      } else {
        const Node& n = count == kLocalNode ? local[index] : t.nodes_[static_cast<std::size_t>(index)];
        const F4 d = boxDistance2(px, py, pz, n.lo, n.hi);
        // The children within the limit (a bit mask, without a branch a child): the nearest next,
        // the others pushed farthest first.
        unsigned mask = within(d, limit);
        if (mask != 0) {
          const int l = __builtin_ctz(mask);
          mask &= mask - 1;
          if (mask != 0) {
            if (top + kW > 128) throw std::length_error("AabbTree: traversal stack exhausted");
            Entry near[kW] = {{d[l], n.index[l], n.count[l]}};
            int m = 1;
            for (; mask; mask &= mask - 1) {
              const int c = __builtin_ctz(mask);
              const Entry x{d[c], n.index[c], n.count[c]};
              int k = m++;
              for (; k > 0 && near[k - 1].d2 < x.d2; --k) near[k] = near[k - 1];  // descending by distance
              near[k] = x;
            }
            for (int k = 0; k < m - 1; ++k) stack[top++] = near[k];
            index = near[m - 1].index;
            count = near[m - 1].count;
          } else {
            index = n.index[l];
            count = n.count[l];
          }
          continue;
        }
      }
      // The next entry from the stack that is still within the limit.
      for (;;) {
        if (top == 0) return;
        const Entry& e = stack[--top];
        if (e.d2 <= limit) {
          index = e.index;
          count = e.count;
          break;
        }
      }
    }
  }
  void setBest2(double b2) {
    best2 = b2;
    limit = threshold(best2, slack);
  }
  NearestTriangle result() const {
    NearestTriangle r = best;
    if (r.triangle >= 0) r.distance = std::sqrt(best2);
    return r;
  }

  const AabbTree& t;
  const Eigen::Vector3d p;
  double best2;
  const float fx, fy, fz;
  const double slack;  // |p - its float|: 0 for a point given as float, as a cloud's are
  const float pscale;
  float limit = 0;
  int skip = -1;  // the hint, tested already
  NearestTriangle best;
};

NearestTriangle AabbTree::nearest(const Eigen::Vector3d& p, double max_distance, int hint, const Start* from) const {
  if (tris_.empty()) return {};
  Query q(*this, p, max_distance, hint);
  if (std::isfinite(q.fx) && std::isfinite(q.fy) && std::isfinite(q.fz)) {
    // The largest radius about p inside the start's region (a hair less: the sums' rounding).
    double room = 0;
    if (from && from->useful) {
      room = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) room = std::min({room, p[k] - from->lo[k], from->hi[k] - p[k]});
      room *= 1 - 1e-9;
    }
    if (!(room > 0)) {
      q.walk(nullptr);
    } else if (q.best2 <= room * room) {
      q.walk(from->nodes);
    } else {
      // The best so far reaches out of the region (a poor hint, or none): the nearest within the
      // region first, from the start; only if there is none, the search from the root.
      const NearestTriangle far = q.best;
      const double far2 = q.best2;
      q.best = NearestTriangle();
      q.setBest2(room * room);
      q.walk(from->nodes);
      if (q.best.triangle < 0) {
        q.best = far;
        q.setBest2(far2);
        q.walk(nullptr);
      }
    }
  } else {  // beyond float range (or NaN): no float bound holds there; every triangle, exactly
    for (int k = 0; k < static_cast<int>(tris_.size()); ++k) q.consider(k);
  }
  return q.result();
}

Eigen::Vector3d AabbTree::normalOf(const Tri& t) const {
  const Eigen::Vector3d &a = vertex(t, 0), &b = vertex(t, 1), &c = vertex(t, 2);
  return (b - a).cross(c - a).normalized();
}

Eigen::Vector3d AabbTree::normal(int triangle) const {
  const int s = slot_.at(static_cast<std::size_t>(triangle));
  return s >= 0 ? normalOf(tris_[static_cast<std::size_t>(s)]) : Eigen::Vector3d::Zero();
}

}  // namespace bench
