#include "tracking/pose_source.hpp"

namespace parallax {

const char* to_string(PoseSourceState s) {
    switch (s) {
        case PoseSourceState::Waiting: return "waiting";
        case PoseSourceState::Streaming: return "streaming";
        case PoseSourceState::Stale: return "stale";
        case PoseSourceState::Ended: return "ended";
    }
    return "unknown";
}

}  // namespace parallax
