#include "motion/BvhParser.h"

#include "motion/BvhError.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unordered_set>
#include <vector>

namespace feint::motion {
namespace {

/// One whitespace-separated word of the file and the line it sits on.
struct Token {
    std::string_view text;
    int line = 0;
};

/// The file cut into lines, each cut into words; line numbers are 1-based.
struct Lines {
    std::vector<std::vector<std::string_view>> words;  // words[i] is line i + 1

    explicit Lines(std::string_view text) {
        std::size_t start = 0;
        const std::size_t n = text.size();
        while (start <= n) {
            std::size_t end = start;
            while (end < n && text[end] != '\n' && text[end] != '\r') {
                ++end;
            }
            words.push_back(split(text.substr(start, end - start)));
            if (end >= n) {
                break;
            }
            // "\r\n" is one line end; a lone "\r" or "\n" is one too.
            start = end + ((text[end] == '\r' && end + 1 < n && text[end + 1] == '\n') ? 2 : 1);
        }
    }

    static std::vector<std::string_view> split(std::string_view line) {
        std::vector<std::string_view> out;
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() &&
                   (line[i] == ' ' || line[i] == '\t' || line[i] == '\f' || line[i] == '\v')) {
                ++i;
            }
            std::size_t j = i;
            while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\f' &&
                   line[j] != '\v') {
                ++j;
            }
            if (j > i) {
                out.push_back(line.substr(i, j - i));
            }
            i = j;
        }
        return out;
    }

    int count() const { return static_cast<int>(words.size()); }
};

std::string quoted(std::string_view word) {
    constexpr std::size_t kMax = 40;
    std::string out(word.substr(0, kMax));
    for (char& c : out) {
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) {
            c = '?';
        }
    }
    return "'" + out + (word.size() > kMax ? "...'" : "'");
}

/// Parses a whole word as a finite number; false otherwise. A leading '+' is accepted.
bool toDouble(std::string_view word, double& out) {
    if (!word.empty() && word.front() == '+') {
        word.remove_prefix(1);
    }
    if (word.empty()) {
        return false;
    }
    const char* first = word.data();
    const char* last = word.data() + word.size();
    const auto [ptr, ec] = std::from_chars(first, last, out);
    return ec == std::errc() && ptr == last && std::isfinite(out);
}

/// Reads the hierarchy word by word across lines.
class Cursor {
  public:
    Cursor(const Lines& lines, const std::string& origin) : m_lines(lines), m_origin(origin) {}

    [[noreturn]] void fail(int line, const std::string& what) const {
        throw BvhError(m_origin, line, what);
    }

    /// The next word; a missing one means the file was cut short.
    Token next(const char* expected) {
        while (m_line < m_lines.count()) {
            const auto& words = m_lines.words[static_cast<std::size_t>(m_line)];
            if (m_word < words.size()) {
                return {words[m_word++], m_line + 1};
            }
            ++m_line;
            m_word = 0;
        }
        fail(m_lines.count(),
             std::string("unexpected end of file (truncated?): expected ") + expected);
    }

    void expect(std::string_view word, const std::string& what) {
        const Token t = next(what.c_str());
        if (t.text != word) {
            fail(t.line, "expected " + what + ", found " + quoted(t.text));
        }
    }

    double number(const char* what, double max_abs) {
        const Token t = next(what);
        double v = 0.0;
        if (!toDouble(t.text, v)) {
            fail(t.line, std::string(what) + ": " + quoted(t.text) + " is not a finite number");
        }
        if (std::fabs(v) > max_abs) {
            fail(t.line, std::string(what) + ": " + quoted(t.text) + " is out of range");
        }
        return v;
    }

    int integer(const char* what) {
        const Token t = next(what);
        int v = 0;
        const char* last = t.text.data() + t.text.size();
        const auto [ptr, ec] = std::from_chars(t.text.data(), last, v);
        if (ec != std::errc() || ptr != last) {
            fail(t.line, std::string(what) + ": " + quoted(t.text) + " is not an integer");
        }
        return v;
    }

    /// The line after the current word's line: where line-based reading resumes.
    int restOfLineEmptyOrFail() {
        if (m_line < m_lines.count() &&
            m_word < m_lines.words[static_cast<std::size_t>(m_line)].size()) {
            fail(m_line + 1, "unexpected " +
                                 quoted(m_lines.words[static_cast<std::size_t>(m_line)][m_word]) +
                                 " after the value");
        }
        return m_line + 1;
    }

  private:
    const Lines& m_lines;
    const std::string& m_origin;
    int m_line = 0;          // 0-based index into m_lines
    std::size_t m_word = 0;  // next word on that line
};

class Parser {
  public:
    Parser(std::string_view text, const std::string& origin, const BvhParserSettings& settings)
        : m_lines(text), m_settings(settings), m_cursor(m_lines, origin) {}

    BvhFile run() {
        m_cursor.expect("HIERARCHY", "'HIERARCHY'");
        const Token root = m_cursor.next("'ROOT'");
        if (root.text != "ROOT") {
            m_cursor.fail(root.line, "expected 'ROOT', found " + quoted(root.text));
        }
        parseHierarchy(root.line);
        parseMotion();
        return std::move(m_file);
    }

  private:
    void addJoint(int parent, bool end_site, int line) {
        if (static_cast<int>(m_file.joints.size()) >= m_settings.max_joints) {
            m_cursor.fail(
                line, "more than " + std::to_string(m_settings.max_joints) + " joints (the limit)");
        }
        BvhJoint joint;
        joint.parent = parent;
        joint.end_site = end_site;
        joint.line = line;
        if (end_site) {
            m_cursor.expect("Site", "'Site' after 'End'");
            joint.name = m_file.joints[static_cast<std::size_t>(parent)].name + "/End Site";
        } else {
            const Token name = m_cursor.next("a joint name");
            if (name.text == "{" || name.text == "}") {
                m_cursor.fail(name.line, "the joint has no name");
            }
            joint.name = std::string(name.text);
            if (!m_names.insert(joint.name).second) {
                m_cursor.fail(name.line, "joint name " + quoted(name.text) + " is used twice");
            }
        }
        m_cursor.expect("{", "'{'");
        m_cursor.expect("OFFSET", "'OFFSET' of joint '" + joint.name + "'");
        for (int axis = 0; axis < 3; ++axis) {
            joint.offset[axis] = m_cursor.number("OFFSET", m_settings.max_abs_position);
        }
        if (!end_site) {
            parseChannels(joint);
        }
        m_file.joints.push_back(std::move(joint));
    }

    void parseChannels(BvhJoint& joint) {
        const Token keyword = m_cursor.next("'CHANNELS'");
        if (keyword.text != "CHANNELS") {
            m_cursor.fail(keyword.line, "joint '" + joint.name + "': expected 'CHANNELS', found " +
                                            quoted(keyword.text));
        }
        const int count = m_cursor.integer("CHANNELS count");
        if (count < 0 || count > 6) {
            m_cursor.fail(keyword.line, "joint '" + joint.name + "': CHANNELS count " +
                                            std::to_string(count) + " is not in 0..6");
        }
        joint.first_channel = m_file.channel_count;
        for (int i = 0; i < count; ++i) {
            const Token t = m_cursor.next("a channel name");
            const std::optional<BvhChannel> channel = bvhChannelFromName(t.text);
            if (!channel) {
                m_cursor.fail(t.line, "joint '" + joint.name + "': " + quoted(t.text) +
                                          " is not a channel (CHANNELS declares " +
                                          std::to_string(count) + ")");
            }
            for (BvhChannel c : joint.channels) {
                if (c == *channel) {
                    m_cursor.fail(
                        t.line, "joint '" + joint.name + "': channel " + quoted(t.text) + " twice");
                }
            }
            joint.channels.push_back(*channel);
        }
        m_file.channel_count += count;
    }

    // An explicit stack instead of recursion: thousands of nested JOINTs cannot overflow it,
    // and the depth cap turns them into a clear error.
    void parseHierarchy(int root_line) {
        addJoint(-1, false, root_line);
        std::vector<int> open = {0};
        while (!open.empty()) {
            const Token t = m_cursor.next("'JOINT', 'End Site' or '}'");
            if (t.text == "JOINT") {
                if (static_cast<int>(open.size()) > m_settings.max_depth) {
                    m_cursor.fail(t.line, "joints nest deeper than " +
                                              std::to_string(m_settings.max_depth) +
                                              " levels (the limit)");
                }
                addJoint(open.back(), false, t.line);
                open.push_back(static_cast<int>(m_file.joints.size()) - 1);
            } else if (t.text == "End") {
                addJoint(open.back(), true, t.line);
                m_cursor.expect("}", "'}' closing the End Site");
            } else if (t.text == "}") {
                open.pop_back();
            } else if (t.text == "ROOT") {
                m_cursor.fail(t.line, "a second ROOT is not supported");
            } else {
                m_cursor.fail(
                    t.line, "in joint '" +
                                m_file.joints[static_cast<std::size_t>(open.back())].name +
                                "': expected 'JOINT', 'End Site' or '}', found " + quoted(t.text));
            }
        }
    }

    void parseMotion() {
        m_cursor.expect("MOTION", "'MOTION' after the hierarchy");
        const Token frames = m_cursor.next("'Frames:'");
        if (frames.text != "Frames:") {
            m_cursor.fail(frames.line, "expected 'Frames:', found " + quoted(frames.text));
        }
        const int count = m_cursor.integer("Frames");
        if (count < 1 || count > m_settings.max_frames) {
            m_cursor.fail(frames.line, "Frames: " + std::to_string(count) + " is not in 1.." +
                                           std::to_string(m_settings.max_frames));
        }
        m_cursor.restOfLineEmptyOrFail();
        m_cursor.expect("Frame", "'Frame Time:'");
        const Token time = m_cursor.next("'Frame Time:'");
        if (time.text != "Time:") {
            m_cursor.fail(time.line, "expected 'Frame Time:', found " + quoted(time.text));
        }
        const double dt = m_cursor.number("Frame Time", 1e300);
        if (!(dt >= m_settings.min_frame_time_s && dt <= m_settings.max_frame_time_s)) {
            std::ostringstream s;
            s << "Frame Time: " << dt << " s is not in [" << m_settings.min_frame_time_s << ", "
              << m_settings.max_frame_time_s << "]";
            m_cursor.fail(time.line, s.str());
        }
        m_file.frame_count = count;
        m_file.frame_time_s = dt;
        readFrames(m_cursor.restOfLineEmptyOrFail());
    }

    void readFrames(int first_line_index) {
        const int channels = m_file.channel_count;
        const int count = m_file.frame_count;
        // Reserve no more than the lines can hold: a lying "Frames:" cannot make us allocate.
        const int available = m_lines.count() - first_line_index;
        m_file.values.reserve(static_cast<std::size_t>(std::min(count, std::max(available, 0))) *
                              static_cast<std::size_t>(channels));
        // Which joint and channel each value column belongs to, for error messages.
        std::vector<std::pair<int, BvhChannel>> column;
        for (std::size_t j = 0; j < m_file.joints.size(); ++j) {
            for (BvhChannel c : m_file.joints[j].channels) {
                column.emplace_back(static_cast<int>(j), c);
            }
        }
        int read = 0;
        int line = first_line_index;
        for (; line < m_lines.count(); ++line) {
            const auto& words = m_lines.words[static_cast<std::size_t>(line)];
            if (words.empty()) {
                continue;  // blank lines (a trailing one is common) carry no frame
            }
            if (read == count) {
                m_cursor.fail(line + 1, "more motion lines than 'Frames: " + std::to_string(count) +
                                            "' declares");
            }
            if (read == 0) {
                m_file.first_motion_line = line + 1;
            }
            if (static_cast<int>(words.size()) != channels) {
                m_cursor.fail(line + 1, "frame " + std::to_string(read) + " has " +
                                            std::to_string(words.size()) +
                                            " values, the hierarchy " + "declares " +
                                            std::to_string(channels) + " channels");
            }
            for (int i = 0; i < channels; ++i) {
                const auto [joint, channel] = column[static_cast<std::size_t>(i)];
                const bool rotation = channel == BvhChannel::Xrotation ||
                                      channel == BvhChannel::Yrotation ||
                                      channel == BvhChannel::Zrotation;
                const std::string_view word = words[static_cast<std::size_t>(i)];
                double v = 0.0;
                const std::string where = "frame " + std::to_string(read) + ", value " +
                                          std::to_string(i + 1) + " (joint '" +
                                          m_file.joints[static_cast<std::size_t>(joint)].name +
                                          "', " + std::string(bvhChannelName(channel)) + "): ";
                if (!toDouble(word, v)) {
                    m_cursor.fail(line + 1, where + quoted(word) + " is not a finite number");
                }
                if (std::fabs(v) >
                    (rotation ? m_settings.max_abs_rotation : m_settings.max_abs_position)) {
                    m_cursor.fail(line + 1, where + quoted(word) + " is out of range");
                }
                m_file.values.push_back(v);
            }
            ++read;
        }
        if (read < count) {
            m_cursor.fail(m_lines.count(), "truncated: 'Frames: " + std::to_string(count) +
                                               "' declared, the file ends after " +
                                               std::to_string(read) + " frames");
        }
    }

    Lines m_lines;
    const BvhParserSettings& m_settings;
    Cursor m_cursor;
    BvhFile m_file;
    std::unordered_set<std::string> m_names;
};

}  // namespace

BvhFile parseBvh(std::string_view text, const std::string& origin,
                 const BvhParserSettings& settings) {
    return Parser(text, origin, settings).run();
}

BvhFile loadBvh(const std::string& path, const BvhParserSettings& settings) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw BvhError(path, 0, "cannot be read");
    }
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) {
        throw BvhError(path, 0, "cannot be read");
    }
    if (static_cast<std::size_t>(size) > settings.max_file_bytes) {
        throw BvhError(
            path, 0,
            "is larger than " + std::to_string(settings.max_file_bytes) + " bytes (the limit)");
    }
    in.seekg(0, std::ios::beg);
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), size);
    if (!in) {
        throw BvhError(path, 0, "cannot be read");
    }
    return parseBvh(text, path, settings);
}

}  // namespace feint::motion
