#pragma once

namespace CLI {
class App;
}

namespace feint::app {

/// `feint-motion synth --out FILE`: synthesizes the default motion library and writes it.
void addSynthCommand(CLI::App& app);

/// `feint-motion summary [--library FILE] [--json]`: one row of measurements per clip.
void addSummaryCommand(CLI::App& app);

/// `feint-motion import-bvh ...`: brings a clip in from BVH captures (MotionImportCommand.cpp).
void addImportBvhCommand(CLI::App& app);

/// `feint-motion mocap-walk BVH... [--out FILE] [--json]`: a walking library cut from captured
/// takes (MotionMocapCommand.cpp).
void addMocapWalkCommand(CLI::App& app);

/// `feint-motion pose-vectors --out FILE`: the shared pose vectors (MotionPoseVectorsCommand.cpp).
void addPoseVectorsCommand(CLI::App& app);

/// `feint-motion graph [--graph thesis|exits] [--json]`: the motion graph the avatars play
/// (MotionGraphCommand.cpp).
void addGraphCommand(CLI::App& app);

/// `feint-motion quality [--graph thesis|exits] [--log FILE]... [--json]`: foot skating, ground
/// penetration, blend roughness and hyperextension (MotionQualityCommand.cpp).
void addQualityCommand(CLI::App& app);

}  // namespace feint::app
