// The field list of every message: wire name, meaning name, rule. The C++ codec holds the same
// lists (protocol/cpp/src/MessageFields.h); README.md and schemas/ document them. Change all
// four together.

export const ROLE_NAMES = ['shooter', 'pilot', 'spectator', 'bot', 'operator'];
export const COMMAND_NAMES = ['none', 'forward', 'left', 'right', 'back'];
export const ROCKET_OUTCOME_NAMES = ['hit', 'obstacle', 'expired'];
/** The 16 body parts by index (the simulation's BodyPart order). */
export const PART_NAMES = [
  'pelvis', 'abdomen', 'chest', 'head', 'upper_arm_left', 'forearm_left', 'hand_left',
  'upper_arm_right', 'forearm_right', 'hand_right', 'thigh_left', 'shin_left', 'foot_left',
  'thigh_right', 'shin_right', 'foot_right',
];

export const MAX_U32 = 4294967295;
const MAX_ID16 = 65535;
const MAX_SAFE = Number.MAX_SAFE_INTEGER;
const MAX_MM = 1000000;
const MAX_MMPS = 1000000;
const MAX_YAW = 31416;
const MAX_PITCH = 15708;
const MAX_OFFSET = 600000;
const MAX_HEALTH = 1000000;
const MAX_PRIORITY = 1000000000000;
const METRES = 1000;
const RADIANS = 10000;
const HEALTH = 10;
const PRIORITY = 10000;

/** String rules: length in UTF-8 bytes and a character set. */
export const ROOM = { min: 1, max: 32, charset: 'ident' };
export const SCENE = { min: 1, max: 64, charset: 'ident' };
export const NAME = { min: 1, max: 32, charset: 'text' };
export const TOKEN = { min: 1, max: 128, charset: 'token' };
export const URL = { min: 1, max: 256, charset: 'token' };
export const CODE = { min: 1, max: 32, charset: 'code' };
export const MESSAGE = { min: 0, max: 256, charset: 'text' };
export const POINTER = { min: 0, max: 128, charset: 'text' };

const int = (w, m, lo, hi) => ({ kind: 'int', w, m, lo, hi });
const optInt = (w, m, lo, hi) => ({ kind: 'int', w, m, lo, hi, optional: true });
const fixed = (w, m, scale, lo, hi) => ({ kind: 'fixed', w, m, scale, lo, hi });
const optFixed = (w, m, scale, lo, hi) => ({ kind: 'fixed', w, m, scale, lo, hi, optional: true });
const vec = (n, w, m, scale, lo, hi) => ({ kind: 'vec', n, w, m, scale, lo, hi });
const flag = (w, m) => ({ kind: 'flag', w, m });
const str = (w, m, rule) => ({ kind: 'str', w, m, rule });
const optStr = (w, m, rule) => ({ kind: 'str', w, m, rule, optional: true });
const name = (w, m, names) => ({ kind: 'name', w, m, names });
const optName = (w, m, names) => ({ kind: 'name', w, m, names, optional: true });
const intList = (w, m, lo, hi, max) => ({ kind: 'intList', w, m, lo, hi, max });
const versions = (w, m) => ({ kind: 'versions', w, m });
const list = (w, m, of, max, tuple = false) => ({ kind: 'list', w, m, of, max, tuple });

const position = (w, m) => vec(3, w, m, METRES, -MAX_MM, MAX_MM);
const yaw = (w, m) => fixed(w, m, RADIANS, -MAX_YAW, MAX_YAW);

/** Nested element layouts. */
export const SEGMENT = [
  int('a', 'avatar', 0, MAX_ID16),
  int('c', 'clip', 0, 65535),
  int('dt', 'start_offset_ms', -MAX_OFFSET, MAX_OFFSET),
  fixed('x', 'x_m', METRES, -MAX_MM, MAX_MM),
  fixed('z', 'z_m', METRES, -MAX_MM, MAX_MM),
  yaw('y', 'yaw_rad'),
  optInt('b', 'blend_frames', 0, 255),
];
const AVATAR = [
  int('a', 'avatar', 0, MAX_ID16),
  fixed('hp', 'health', HEALTH, 0, MAX_HEALTH),
  optInt('pl', 'pilot', 1, MAX_ID16),
];
const ROCKET = [
  int('r', 'rocket', 0, MAX_U32),
  int('pl', 'shooter', 0, MAX_ID16),
  position('p', 'position_m'),
  vec(3, 'v', 'velocity_mps', METRES, -MAX_MMPS, MAX_MMPS),
  int('life', 'life_ms', 0, MAX_OFFSET),
];
const ROCKET_END = [
  int('r', 'rocket', 0, MAX_U32),
  name('how', 'outcome', ROCKET_OUTCOME_NAMES),
  position('p', 'position_m'),
  optInt('a', 'avatar', 0, MAX_ID16),
  optName('part', 'part', PART_NAMES),
  optFixed('dmg', 'damage', HEALTH, 0, MAX_HEALTH),
];
const HEALTH_CHANGE = [int('a', 'avatar', 0, MAX_ID16), fixed('hp', 'health', HEALTH, 0, MAX_HEALTH)];
const KNOCKOUT = [int('a', 'avatar', 0, MAX_ID16), int('by', 'by', 0, MAX_ID16)];
const SCORE = [
  int('pl', 'player', 1, MAX_ID16),
  int('shots', 'shots', 0, MAX_U32),
  int('hits', 'hits', 0, MAX_U32),
  int('ko', 'knockouts', 0, MAX_U32),
];
const PLAYER = [int('pl', 'player', 1, MAX_ID16), name('role', 'role', ROLE_NAMES), str('name', 'name', NAME)];
const TREE_NODE = [
  int('parent', 'parent', -1, 511),
  int('c', 'clip', 0, 65535),
  fixed('x', 'x_m', METRES, -MAX_MM, MAX_MM),
  fixed('z', 'z_m', METRES, -MAX_MM, MAX_MM),
  int('dt', 'start_offset_ms', -MAX_OFFSET, MAX_OFFSET),
  fixed('pri', 'priority', PRIORITY, -MAX_PRIORITY, MAX_PRIORITY),
  flag('dead', 'dead'),
];

/** Client-to-server messages by type. */
export const CLIENT_MESSAGES = {
  hello: [
    versions('v', 'versions'),
    name('role', 'role', ROLE_NAMES),
    str('room', 'room', ROOM),
    optStr('name', 'name', NAME),
    optInt('a', 'avatar', 0, MAX_ID16),
    optStr('token', 'token', TOKEN),
  ],
  ping: [int('id', 'id', 0, MAX_U32), int('ct', 'client_time_ms', 0, MAX_SAFE)],
  cam: [
    int('seq', 'seq', 0, MAX_U32),
    position('p', 'position_m'),
    yaw('yaw', 'yaw_rad'),
    fixed('pitch', 'pitch_rad', RADIANS, -MAX_PITCH, MAX_PITCH),
  ],
  fire: [
    int('seq', 'seq', 0, MAX_U32),
    position('p', 'origin_m'),
    yaw('yaw', 'yaw_rad'),
    fixed('pitch', 'pitch_rad', RADIANS, -MAX_PITCH, MAX_PITCH),
  ],
  cmd: [int('seq', 'seq', 0, MAX_U32), name('c', 'command', COMMAND_NAMES), yaw('vy', 'view_yaw_rad')],
  sub_pose: [int('hz', 'rate_hz', 0, 30), intList('a', 'avatars', 0, MAX_ID16, 256)],
  sub_tree: [int('a', 'avatar', 0, MAX_ID16), int('hz', 'rate_hz', 0, 10), int('max', 'max_nodes', 1, 512)],
  op_create: [str('token', 'token', TOKEN), str('room', 'room', ROOM), str('scene', 'scene', SCENE)],
  op_reset: [str('token', 'token', TOKEN), str('room', 'room', ROOM)],
  op_fill: [str('token', 'token', TOKEN), str('room', 'room', ROOM), int('n', 'avatar_count', 0, 10000)],
  op_spawn: [
    str('token', 'token', TOKEN),
    str('room', 'room', ROOM),
    vec(2, 'p', 'position_m', METRES, -MAX_MM, MAX_MM),
    yaw('y', 'yaw_rad'),
  ],
};

/** Server-to-client JSON messages by type. */
export const SERVER_MESSAGES = {
  welcome: [
    int('v', 'version', 1, 65535),
    name('role', 'role', ROLE_NAMES),
    str('room', 'room', ROOM),
    int('pl', 'player', 1, MAX_ID16),
    optInt('a', 'avatar', 0, MAX_ID16),
    int('t', 'server_time_ms', 0, MAX_U32),
    int('hz', 'tick_hz', 1, 1000),
    str('lib', 'library_url', URL),
    str('scene', 'scene_url', URL),
    position('bmin', 'bounds_min_m'),
    position('bmax', 'bounds_max_m'),
  ],
  pong: [int('id', 'id', 0, MAX_U32), int('ct', 'client_time_ms', 0, MAX_SAFE), int('t', 'server_time_ms', 0, MAX_U32)],
  events: [
    int('t', 'time_ms', 0, MAX_U32),
    list('join', 'joined', PLAYER, 256),
    list('spawn', 'spawned', AVATAR, 1024),
    list('seg', 'segments', SEGMENT, 1024, true),
    list('launch', 'launched', ROCKET, 1024),
    list('end', 'ended', ROCKET_END, 1024),
    list('hp', 'health', HEALTH_CHANGE, 1024),
    list('ko', 'knockouts', KNOCKOUT, 1024),
    list('score', 'scores', SCORE, 256),
    intList('rm', 'removed', 0, MAX_ID16, 1024),
    // Version 6: avatars that left the client's interest, dropped as if removed (README.md).
    intList('far', 'far', 0, MAX_ID16, 1024),
    intList('left', 'left', 1, MAX_ID16, 256),
    optInt('rnd', 'round', 1, MAX_U32),
    optInt('rend', 'round_end_ms', 0, MAX_U32),
  ],
  keyframe: [
    int('t', 'time_ms', 0, MAX_U32),
    list('avatars', 'avatars', AVATAR, 1024),
    list('seg', 'segments', SEGMENT, 4096, true),
    list('rockets', 'rockets', ROCKET, 4096),
    list('players', 'players', PLAYER, 1024),
    list('scores', 'scores', SCORE, 1024),
    optInt('rnd', 'round', 1, MAX_U32),
    optInt('rend', 'round_end_ms', 0, MAX_U32),
    optInt('part', 'part', 0, 65534),
    optInt('parts', 'parts', 2, 65535),
  ],
  error: [
    str('code', 'code', CODE),
    str('msg', 'message', MESSAGE),
    str('field', 'field', POINTER),
    intList('versions', 'supported_versions', 1, 65535, 16),
  ],
  tree: [
    int('t', 'time_ms', 0, MAX_U32),
    int('a', 'avatar', 0, MAX_ID16),
    int('total', 'total_nodes', 0, 100000000),
    list('n', 'nodes', TREE_NODE, 512, true),
    intList('best', 'best_path', 0, 511, 512),
    optInt('rem', 'last_remaining', 0, 100000000),
    optInt('del', 'last_deleted', 0, 100000000),
    optInt('exp', 'last_expansions', 0, MAX_U32),
    optInt('grow', 'expansions_since_commit', 0, MAX_U32),
    optInt('bud', 'budget_nodes', 0, MAX_U32),
  ],
  op_ok: [str('op', 'op', CODE), str('room', 'room', ROOM), intList('a', 'avatars', 0, MAX_ID16, 1024)],
  fire_ack: [int('seq', 'seq', 0, MAX_U32), flag('ok', 'accepted'), optInt('r', 'rocket', 0, MAX_U32), optStr('why', 'reason', CODE)],
};
