// Disjoint sets over 0..n-1 with path halving: the grouping the fillet chains, hole
// regions and the outer stage's bottom groups share.
#ifndef SHELLSEG_CORE_UNION_FIND_H_
#define SHELLSEG_CORE_UNION_FIND_H_

#include <numeric>
#include <vector>

namespace shellseg {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void Union(int a, int b) { parent[Find(a)] = Find(b); }
};

}  // namespace shellseg

#endif  // SHELLSEG_CORE_UNION_FIND_H_
