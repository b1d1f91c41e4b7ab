#pragma once
// Named per-element arrays (per vertex or per tet): active flag, front id, distance, quality, ...
// Writers dump every array as a field, so adding a diagnostic needs no writer code.
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "core/mesh/renumber.h"

namespace advol {

class AttributeStore {
 public:
  AttributeStore() = default;
  AttributeStore(const AttributeStore&) = default;
  AttributeStore(AttributeStore&&) = default;
  AttributeStore& operator=(AttributeStore&&) = default;
  // Copies o's arrays into this store's arrays of the same name, in place: a pointer to one of them
  // (EdgeSizing holds one) stays valid when a mesh is put back from a snapshot. std::map's own
  // copy assignment reuses its nodes for whichever keys come first, so such a pointer would read
  // another array (reach_target.cpp's put-backs did, until session 11).
  AttributeStore& operator=(const AttributeStore& o) {
    if (this == &o) return *this;
    for (auto it = arrays_.begin(); it != arrays_.end();) it = o.arrays_.count(it->first) ? std::next(it) : arrays_.erase(it);
    for (const auto& [name, values] : o.arrays_) arrays_[name] = values;
    size_ = o.size_;
    return *this;
  }
  // The array called `name`, created with `fill` for every element if it does not exist yet.
  std::vector<double>& get_or_add(const std::string& name, double fill = 0.0) {
    auto it = arrays_.find(name);
    if (it == arrays_.end()) it = arrays_.emplace(name, std::vector<double>(size_, fill)).first;
    return it->second;
  }
  const std::vector<double>* find(const std::string& name) const {
    auto it = arrays_.find(name);
    return it == arrays_.end() ? nullptr : &it->second;
  }
  void erase(const std::string& name) { arrays_.erase(name); }
  const std::map<std::string, std::vector<double>>& all() const { return arrays_; }

  size_t size() const { return size_; }
  void resize(size_t n) {
    size_ = n;
    for (auto& [name, values] : arrays_) values.resize(n, 0.0);
  }
  // Keep element old_index at new position map[old_index]; map[i] < 0 drops element i.
  void remap(const std::vector<int>& map, size_t new_size) {
    for (auto& [name, values] : arrays_) values = renumbered(values, map, new_size, 0.0);
    size_ = new_size;
  }

 private:
  size_t size_ = 0;
  std::map<std::string, std::vector<double>> arrays_;
};

}  // namespace advol
