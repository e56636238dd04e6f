#pragma once

#include "motion/MotionGraph.h"
#include "motion/MotionLibrary.h"
#include "motion/MotionSegment.h"

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace feint::motion {

/// A motion log that cannot be used, with a message naming the line and the field at fault.
class MotionLogError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The committed motion of one avatar over one run: its segments in time order, each one
/// following the one before (MotionLibrary::successorPlacement, advanceSeconds).
struct LoggedAvatar {
    std::string run;  ///< which run it played in ("scene_c", "arena_crowd", ...)
    int avatar = 0;   ///< its number in that run
    std::vector<MotionSegment> segments;
    std::vector<int> lines;  ///< the file line of each segment (0 when not read from a file)
};

/// What avatars played, as a file of JSON lines: a header naming the motion graph their clip
/// ids are pieces of, then one line per segment. Written by the lab and by a server replay,
/// read by `feint-motion quality`. The format is in server/motion/README.md, "Motion logs".
struct MotionLog {
    MotionGraphSettings graph;  ///< the graph of the default library the clips are pieces of
    int pieces = 0;             ///< how many pieces that graph has
    std::vector<LoggedAvatar> avatars;
};

/// Writes a log: the header, then every avatar's segments in order.
void writeMotionLog(std::ostream& out, const MotionLog& log);

/// Reads a log, checking every line's fields and that each avatar's segments are in time
/// order; throws MotionLogError naming `source` and the line. Clip ids are checked against
/// the graph by checkMotionLog.
MotionLog readMotionLog(std::istream& in, const std::string& source);

/// Checks a log against the pieces its clips are of: every clip exists, and every segment
/// follows the one before as the library plays them (clip among the predecessor's `next`,
/// start and placement where the predecessor puts its successor). Throws MotionLogError
/// naming `source` and the line.
void checkMotionLog(const MotionLog& log, const MotionLibrary& pieces, const std::string& source);

}  // namespace feint::motion
