// Copyright 2026 grasp3 maintainers
//
// Redistribution and use in source and binary forms, with or without
// modification, are permitted provided that the following conditions are met:
//
//    * Redistributions of source code must retain the above copyright
//      notice, this list of conditions and the following disclaimer.
//
//    * Redistributions in binary form must reproduce the above copyright
//      notice, this list of conditions and the following disclaimer in the
//      documentation and/or other materials provided with the distribution.
//
//    * Neither the name of the grasp3 maintainers nor the names of its
//      contributors may be used to endorse or promote products derived from
//      this software without specific prior written permission.
//
// THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS"
// AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE
// IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE
// ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER OR CONTRIBUTORS BE
// LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL, EXEMPLARY, OR
// CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF
// SUBSTITUTE GOODS OR SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS
// INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN
// CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE)
// ARISING IN ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
// POSSIBILITY OF SUCH DAMAGE.

// The active set of a cell (paper, section V): direction keys 0..K-1 in angular order with
// cyclic successor and predecessor queries, as grasp3_core/three_finger/active_set.py answers
// them (there a Fenwick tree; here a bitset with a summary level per 64 words, so that a query
// is a few word scans), plus per key a doubly linked list of its active sites (the walk
// reports the most recently added site of a key).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace grasp3
{

// A set of integers 0..K-1: bit levels, level 0 the set itself, each word of level i + 1
// telling which words of level i are non-zero.
class KeyBits
{
public:
  explicit KeyBits(int64_t K)
  : K_(K)
  {
    int64_t size = K;
    do {
      size = (size + 63) / 64;
      levels_.emplace_back(size, 0);
    } while (size > 1);
  }

  void clear()
  {
    for (auto & level : levels_) {
      std::fill(level.begin(), level.end(), 0);
    }
  }

  void set(int64_t k)
  {
    for (auto & level : levels_) {
      const uint64_t bit = uint64_t{1} << (k & 63);
      const bool was_zero = level[k >> 6] == 0;
      level[k >> 6] |= bit;
      if (!was_zero) {
        return;
      }
      k >>= 6;
    }
  }

  void reset(int64_t k)
  {
    for (auto & level : levels_) {
      level[k >> 6] &= ~(uint64_t{1} << (k & 63));
      if (level[k >> 6] != 0) {
        return;
      }
      k >>= 6;
    }
  }

  // The smallest member >= j (0 <= j), or -1.
  int64_t first_from(int64_t j) const
  {
    if (j >= K_) {
      return -1;
    }
    const size_t depth = levels_.size();
    size_t i = 0;
    // climb until a word holds a member at or after the position
    for (; i < depth; ++i) {
      const std::vector<uint64_t> & level = levels_[i];
      const int64_t w = j >> 6;
      if (w >= static_cast<int64_t>(level.size())) {
        return -1;
      }
      const uint64_t bits = level[w] & (~uint64_t{0} << (j & 63));
      if (bits) {
        j = (w << 6) + __builtin_ctzll(bits);
        break;
      }
      j = w + 1;
    }
    if (i == depth) {
      return -1;
    }
    // descend to the first member below
    while (i-- > 0) {
      j = (j << 6) + __builtin_ctzll(levels_[i][j]);
    }
    return j;
  }

  // The largest member <= j (j < K), or -1.
  int64_t last_upto(int64_t j) const
  {
    if (j < 0) {
      return -1;
    }
    const size_t depth = levels_.size();
    size_t i = 0;
    for (; i < depth; ++i) {
      const int64_t w = j >> 6;
      const int s = static_cast<int>(j & 63);
      const uint64_t mask = s == 63 ? ~uint64_t{0} : ((uint64_t{1} << (s + 1)) - 1);
      const uint64_t bits = levels_[i][w] & mask;
      if (bits) {
        j = (w << 6) + 63 - __builtin_clzll(bits);
        break;
      }
      j = w - 1;
      if (j < 0) {
        return -1;
      }
    }
    if (i == depth) {
      return -1;
    }
    while (i-- > 0) {
      j = (j << 6) + 63 - __builtin_clzll(levels_[i][j]);
    }
    return j;
  }

private:
  int64_t K_;
  std::vector<std::vector<uint64_t>> levels_;
};

class ActiveKeys
{
public:
  ActiveKeys(int64_t K, int64_t n)
  : K_(K), bits_(K), count_(K, 0), head_(K, -1), next_(n, -1), prev_(n, -1)
  {
  }

  // Empty the set: O(K).
  void clear()
  {
    bits_.clear();
    std::fill(count_.begin(), count_.end(), 0);
    std::fill(head_.begin(), head_.end(), -1);
    present_ = 0;
  }

  // Add site e under key k, at the head of k's list.
  void insert(int64_t e, int64_t k)
  {
    next_[e] = head_[k];
    prev_[e] = -1;
    if (head_[k] >= 0) {
      prev_[head_[k]] = e;
    }
    head_[k] = e;
    if (++count_[k] == 1) {
      bits_.set(k);
      ++present_;
    }
  }

  // Remove site e (active under key k).
  void erase(int64_t e, int64_t k)
  {
    if (prev_[e] >= 0) {
      next_[prev_[e]] = next_[e];
    } else {
      head_[k] = next_[e];
    }
    if (next_[e] >= 0) {
      prev_[next_[e]] = prev_[e];
    }
    if (--count_[k] == 0) {
      bits_.reset(k);
      --present_;
    }
  }

  // First present key >= j, cyclically; -1 if the set is empty.
  int64_t next_from(int64_t j) const
  {
    if (present_ == 0) {
      return -1;
    }
    const int64_t k = bits_.first_from(std::max<int64_t>(j, 0));
    return k >= 0 ? k : bits_.first_from(0);
  }

  // Last present key <= j, cyclically; -1 if the set is empty.
  int64_t prev_from(int64_t j) const
  {
    if (present_ == 0) {
      return -1;
    }
    const int64_t k = bits_.last_upto(std::min(j, K_ - 1));
    return k >= 0 ? k : bits_.last_upto(K_ - 1);
  }

  // The most recently added active site of key k.
  int64_t head(int64_t k) const {return head_[k];}

private:
  int64_t K_;
  int64_t present_ = 0;
  KeyBits bits_;
  std::vector<int32_t> count_;
  std::vector<int64_t> head_, next_, prev_;
};

}  // namespace grasp3
