#include "core/ops/index_order_visits.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <queue>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace advol {

void visit_in_index_order(const TetMesh& mesh, const std::vector<int>& vertices, const std::vector<char>& chained,
                          const std::function<void(int)>& visit) {
  const int n = static_cast<int>(vertices.size());
  if (n == 0) return;
  // Slots: positions in `vertices`, so slot order is index order.
  std::vector<int> slot(mesh.num_vertices(), -1);
  for (int k = 0; k < n; ++k) slot[vertices[k]] = k;
  // Each visit's later neighbours (its successors), with repeats: an edge lies in several tets.
  std::vector<int> offsets(n + 1, 0);
  auto for_each_order_pair = [&](auto&& add) {
    for (int t = 0; t < mesh.tet_slots(); ++t) {
      if (!mesh.alive(t)) continue;
      const Tet& tet = mesh.tets[t];
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          if (slot[tet[i]] >= 0 && slot[tet[j]] > slot[tet[i]]) add(slot[tet[i]], slot[tet[j]]);
    }
    int previous = -1;
    for (int k = 0; k < n; ++k) {
      if (chained.empty() || !chained[vertices[k]]) continue;
      if (previous >= 0) add(previous, k);
      previous = k;
    }
  };
  for_each_order_pair([&](int a, int) { ++offsets[a + 1]; });
  for (int k = 0; k < n; ++k) offsets[k + 1] += offsets[k];
  std::vector<int> successors(offsets[n]);
  {
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for_each_order_pair([&](int a, int b) { successors[fill[a]++] = b; });
  }
  // Repeats removed in place; ends[a] marks where a's distinct successors stop.
  std::vector<int> ends(n);
  tbb::parallel_for(0, n, [&](int a) {
    auto first = successors.begin() + offsets[a], last = successors.begin() + offsets[a + 1];
    std::sort(first, last);
    ends[a] = static_cast<int>(std::unique(first, last) - successors.begin());
  });
  std::unique_ptr<std::atomic<int>[]> pending(new std::atomic<int>[n]);
  std::vector<int> waiting(n, 0);
  for (int a = 0; a < n; ++a)
    for (int s = offsets[a]; s < ends[a]; ++s) ++waiting[successors[s]];
  std::vector<int> ready;
  for (int k = 0; k < n; ++k) {
    pending[k].store(waiting[k], std::memory_order_relaxed);
    if (waiting[k] == 0) ready.push_back(k);
  }
  // Workers take the ready visit of highest priority: chained ones first (the chain is the longest
  // path through the pass), then the lowest index (the predecessors of the next chained visit lie
  // below it). acq_rel on the counts (and the queue's lock) make each visit's writes visible to its
  // successors.
  auto lower_priority = [&](int a, int b) {
    const bool ca = !chained.empty() && chained[vertices[a]], cb = !chained.empty() && chained[vertices[b]];
    return ca != cb ? cb : a > b;
  };
  std::priority_queue<int, std::vector<int>, decltype(lower_priority)> queue(lower_priority, std::move(ready));
  std::mutex lock;
  std::condition_variable changed;
  int in_flight = 0;
  auto work = [&] {
    std::vector<int> released;
    std::unique_lock<std::mutex> hold(lock);
    for (;;) {
      changed.wait(hold, [&] { return !queue.empty() || in_flight == 0; });
      if (queue.empty()) return;  // nothing ready and nothing running: the pass is done
      const int a = queue.top();
      queue.pop();
      ++in_flight;
      hold.unlock();
      visit(vertices[a]);
      released.clear();
      for (int s = offsets[a]; s < ends[a]; ++s)
        if (pending[successors[s]].fetch_sub(1, std::memory_order_acq_rel) == 1) released.push_back(successors[s]);
      hold.lock();
      --in_flight;
      for (int b : released) queue.push(b);
      changed.notify_all();
    }
  };
  const int workers = std::max(1, tbb::this_task_arena::max_concurrency());
  if (workers == 1) work();
  else tbb::parallel_for(0, workers, 1, [&](int) { work(); });
}

}  // namespace advol
