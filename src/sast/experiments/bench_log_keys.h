// SPDX-License-Identifier: BSD-3-Clause
// The experiment properties a benchmark log records besides the experiment's `parameters`.
// Internal to the bench module: bench_log.cpp writes them, bench_log_read.cpp reads them.
#pragma once

namespace sast {
namespace bench_detail {

inline constexpr const char* kShardKey = "shard INTEGER";
inline constexpr const char* kShardsKey = "shards INTEGER";

}  // namespace bench_detail
}  // namespace sast
