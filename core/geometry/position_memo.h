#pragma once
// Values computed at points, kept from one pass to the next by the points' exact coordinates: a
// query of T asked again at the same point gives the same answer, and late in a run most of M's
// boundary sits still from one iteration to the next. find() reads only the last pass's values, so
// many threads may call it at once; keep() collects this pass's (one thread), and next_pass() makes
// them the ones find() reads, forgetting the points no one asked about.
#include <array>
#include <cstdint>
#include <cstring>
#include <unordered_map>

#include "core/geometry/vec3.h"

namespace advol {

template <class Value>
class PositionMemo {
 public:
  const Value* find(const Vec3& p) const {
    const auto it = last_.find(key(p));
    return it == last_.end() ? nullptr : &it->second;
  }
  void keep(const Vec3& p, const Value& value) { current_.emplace(key(p), value); }
  void next_pass() {
    last_.swap(current_);
    current_.clear();
  }

 private:
  using Key = std::array<double, 3>;
  struct KeyHash {
    size_t operator()(const Key& k) const {
      size_t h = 0;
      for (double x : k) {
        std::uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        h = (h ^ bits) * 0x9E3779B97F4A7C15ULL;
        h ^= h >> 29;
      }
      return h;
    }
  };
  static Key key(const Vec3& p) { return {p.x(), p.y(), p.z()}; }
  std::unordered_map<Key, Value, KeyHash> last_, current_;
};

}  // namespace advol
