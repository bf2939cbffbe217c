#include "NormalOrientation.h"

#include <cmath>
#include <limits>

namespace pcc
{

namespace
{

using Id = std::uint32_t;
constexpr Id NoId = NeighborGraph::NoNeighbor;

// A binary min-heap of point ids keyed by (Key[id], id), with decrease-key: the position of every
// id is kept, so the heap never holds an id twice and its memory is O(N). The id breaks ties, so
// the order of the pops depends only on the keys.
class IndexedHeap
{
public:
  IndexedHeap(std::size_t n, const std::vector<double>& key)
    : Key(key)
    , Position(n, NoId)
  {
  }

  bool Empty() const { return this->Heap.empty(); }
  bool Contains(Id id) const { return this->Position[id] != NoId; }

  void Push(Id id)
  {
    this->Position[id] = static_cast<Id>(this->Heap.size());
    this->Heap.push_back(id);
    this->SiftUp(this->Heap.size() - 1);
  }

  // Key[id] was lowered.
  void Decreased(Id id) { this->SiftUp(this->Position[id]); }

  Id Pop()
  {
    const Id top = this->Heap.front();
    this->Position[top] = NoId;
    const Id last = this->Heap.back();
    this->Heap.pop_back();
    if (!this->Heap.empty())
    {
      this->Heap.front() = last;
      this->Position[last] = 0;
      this->SiftDown(0);
    }
    return top;
  }

private:
  bool Less(Id a, Id b) const
  {
    return this->Key[a] < this->Key[b] || (this->Key[a] == this->Key[b] && a < b);
  }

  void Place(std::size_t slot, Id id)
  {
    this->Heap[slot] = id;
    this->Position[id] = static_cast<Id>(slot);
  }

  void SiftUp(std::size_t slot)
  {
    const Id id = this->Heap[slot];
    while (slot > 0)
    {
      const std::size_t parent = (slot - 1) / 2;
      if (!this->Less(id, this->Heap[parent]))
      {
        break;
      }
      this->Place(slot, this->Heap[parent]);
      slot = parent;
    }
    this->Place(slot, id);
  }

  void SiftDown(std::size_t slot)
  {
    const Id id = this->Heap[slot];
    const std::size_t n = this->Heap.size();
    for (;;)
    {
      std::size_t child = 2 * slot + 1;
      if (child >= n)
      {
        break;
      }
      if (child + 1 < n && this->Less(this->Heap[child + 1], this->Heap[child]))
      {
        ++child;
      }
      if (!this->Less(this->Heap[child], id))
      {
        break;
      }
      this->Place(slot, this->Heap[child]);
      slot = child;
    }
    this->Place(slot, id);
  }

  const std::vector<double>& Key;
  std::vector<Id> Position;
  std::vector<Id> Heap;
};

} // namespace

//------------------------------------------------------------------------------
double EdgeAgreement(const double pi[3], const double ni[3], const double pj[3], const double nj[3],
  OrientationRule rule)
{
  double m[3] = { ni[0], ni[1], ni[2] };
  if (rule == OrientationRule::Reflected)
  {
    double e[3] = { pj[0] - pi[0], pj[1] - pi[1], pj[2] - pi[2] };
    const double length = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    // Coincident points: no bisecting plane; the edge is then as good as one along the surface.
    if (length > 0.0)
    {
      const double along = (ni[0] * e[0] + ni[1] * e[1] + ni[2] * e[2]) / (length * length);
      for (int c = 0; c < 3; ++c)
      {
        m[c] -= 2.0 * along * e[c];
      }
    }
  }
  return m[0] * nj[0] + m[1] * nj[1] + m[2] * nj[2];
}

//------------------------------------------------------------------------------
OrientationSummary OrientNormals(const double* points, double* normals, const unsigned char* valid,
  const NeighborGraph& graph, OrientationRule rule, const std::function<bool(double)>& progress,
  const float* confidence)
{
  OrientationSummary summary;
  const std::size_t n = graph.NumberOfPoints;
  const std::size_t k = static_cast<std::size_t>(graph.K);
  auto isValid = [&](std::size_t i) { return valid == nullptr || valid[i] != 0; };

  // The transpose of the graph (compressed rows): with it, every edge is seen from both ends, so
  // a point that is nobody's neighbour is still reached from its own neighbours.
  std::vector<std::size_t> offsets(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t s = 0; s < k; ++s)
    {
      const Id j = graph.Ids[i * k + s];
      if (j != NoId && j != i)
      {
        ++offsets[j + 1];
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    offsets[i + 1] += offsets[i];
  }
  std::vector<Id> incoming(offsets[n]);
  {
    std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
    {
      for (std::size_t s = 0; s < k; ++s)
      {
        const Id j = graph.Ids[i * k + s];
        if (j != NoId && j != i)
        {
          incoming[fill[j]++] = static_cast<Id>(i);
        }
      }
    }
  }

  // The centroid of the valid points (shifted by the first one, for precision far from 0).
  double centroid[3] = { 0.0, 0.0, 0.0 };
  std::size_t numberValid = 0;
  const double* origin = nullptr;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (isValid(i))
    {
      const double* p = points + 3 * i;
      origin = origin ? origin : p;
      for (int c = 0; c < 3; ++c)
      {
        centroid[c] += p[c] - origin[c];
      }
      ++numberValid;
    }
  }
  if (numberValid == 0)
  {
    return summary;
  }
  for (int c = 0; c < 3; ++c)
  {
    centroid[c] = origin[c] + centroid[c] / static_cast<double>(numberValid);
  }

  std::vector<double> key(n, std::numeric_limits<double>::infinity());
  std::vector<Id> parent(n, NoId);
  std::vector<unsigned char> done(n, 0);
  std::vector<Id> members; // the points of the current component, in the order they joined
  IndexedHeap heap(n, key);
  std::size_t finished = 0;
  constexpr std::size_t ProgressInterval = 1 << 16;

  for (std::size_t root = 0; root < n; ++root)
  {
    if (!isValid(root) || done[root])
    {
      continue;
    }
    members.clear();
    key[root] = 0.0;
    heap.Push(static_cast<Id>(root));
    while (!heap.Empty())
    {
      const Id u = heap.Pop();
      done[u] = 1;
      members.push_back(u);
      double* nu = normals + 3 * static_cast<std::size_t>(u);
      const double* pu = points + 3 * static_cast<std::size_t>(u);
      if (parent[u] != NoId)
      {
        const std::size_t p = parent[u];
        if (EdgeAgreement(points + 3 * p, normals + 3 * p, pu, nu, rule) < 0.0)
        {
          for (int c = 0; c < 3; ++c)
          {
            nu[c] = -nu[c];
          }
        }
      }
      auto relax = [&](Id v)
      {
        if (v == NoId || v == u || done[v] || !isValid(v))
        {
          return;
        }
        const double* pv = points + 3 * static_cast<std::size_t>(v);
        const double* nv = normals + 3 * static_cast<std::size_t>(v);
        // Scaled by the confidences: an edge between two poorly defined normals is expensive, so
        // such points hang off the tree as leaves rather than pass the sign on.
        const double scale = confidence
          ? static_cast<double>(confidence[u]) * static_cast<double>(confidence[v])
          : 1.0;
        const double weight = 1.0 - scale * std::abs(EdgeAgreement(pu, nu, pv, nv, rule));
        if (weight < key[v])
        {
          key[v] = weight;
          parent[v] = u;
          if (heap.Contains(v))
          {
            heap.Decreased(v);
          }
          else
          {
            heap.Push(v);
          }
        }
      };
      for (std::size_t s = 0; s < k; ++s)
      {
        relax(graph.Ids[static_cast<std::size_t>(u) * k + s]);
      }
      for (std::size_t e = offsets[u]; e < offsets[u + 1]; ++e)
      {
        relax(incoming[e]);
      }
      if (++finished % ProgressInterval == 0 && progress &&
        !progress(static_cast<double>(finished) / static_cast<double>(numberValid)))
      {
        summary.Completed = false;
        return summary;
      }
    }

    // The outward sign of the component.
    ++summary.NumberOfComponents;
    double flux = 0.0;
    double reach = 0.0;
    double sum[3] = { 0.0, 0.0, 0.0 };
    for (Id m : members)
    {
      const double* p = points + 3 * static_cast<std::size_t>(m);
      const double* nm = normals + 3 * static_cast<std::size_t>(m);
      const double d[3] = { p[0] - centroid[0], p[1] - centroid[1], p[2] - centroid[2] };
      flux += nm[0] * d[0] + nm[1] * d[1] + nm[2] * d[2];
      reach += std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      for (int c = 0; c < 3; ++c)
      {
        sum[c] += nm[c];
      }
    }
    bool flip = false;
    if (std::abs(flux) > OpenComponentTolerance * reach)
    {
      flip = flux < 0.0;
    }
    else
    {
      ++summary.NumberOfOpenComponents;
      int axis = 0;
      for (int c = 1; c < 3; ++c)
      {
        if (std::abs(sum[c]) > std::abs(sum[axis]))
        {
          axis = c;
        }
      }
      flip = sum[axis] < 0.0;
    }
    if (flip)
    {
      for (Id m : members)
      {
        double* nm = normals + 3 * static_cast<std::size_t>(m);
        for (int c = 0; c < 3; ++c)
        {
          nm[c] = -nm[c];
        }
      }
    }
  }
  if (progress)
  {
    progress(1.0);
  }
  return summary;
}

} // namespace pcc
