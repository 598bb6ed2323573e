#include "engine/event_tree.h"

namespace knudsen::engine {

EventTree::EventTree(int slots) : slots_(slots), leaves_(1) {
  while (leaves_ < slots) leaves_ *= 2;
  node_.assign(2 * leaves_, Node{key_of(kNever), 0});
  for (int k = 0; k < leaves_; ++k) node_[leaves_ + k].slot = k;
  rebuild();
}

void EventTree::rebuild() {
  for (int n = leaves_ - 1; n >= 1; --n) recompute(n);
}

void EventTree::settle(int lo, int hi) {
  for (int a = (leaves_ + lo) >> 1, b = (leaves_ + hi) >> 1; a >= 1; a >>= 1, b >>= 1)
    for (int n = a; n <= b; ++n) recompute(n);
}

}  // namespace knudsen::engine
