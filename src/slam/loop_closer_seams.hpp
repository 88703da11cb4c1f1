#pragma once
// Test seams of the loop closer (private to src/slam). Each is called without the map's mutex
// between a solve on a copy and the check of the map's epoch that decides whether its result
// still applies: where, in a run, another thread may move the whole map. Null in a run (one
// pointer test per verification and per correction); a test sets one to move the map there and
// so take the stale path deterministically.
namespace orbgpu::slam {
class Map;
}

namespace orbgpu::slam::detail::seams {

using MapHook = void (*)(Map&);
// After a candidate's verification on its copy (LoopCloser: verifications_redone).
inline MapHook after_loop_verification = nullptr;
// After the essential graph's solve on its copy (LoopCloser: essential_graphs_redone).
inline MapHook after_essential_graph_solve = nullptr;

}  // namespace orbgpu::slam::detail::seams
