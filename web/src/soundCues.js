// Which of the room's events make which sound, and how loud: the rules (pure, tested in node)
// and the wiring from the room state's events to the Sound. Our own rockets are always heard;
// the others' by their distance from the listener (the camera), not at all beyond HEARING_M.

/** Beyond this distance (metres) from the listener, others' rockets make no sound. */
export const HEARING_M = 60;
/** Within this distance (metres) a sound plays at full gain; beyond, it falls as NEAR_M / d. */
export const NEAR_M = 5;

/** The gain of a sound `d` metres away: 1 up to NEAR_M, then NEAR_M / d, 0 beyond HEARING_M. */
export function distanceGain(d) {
  if (!(d <= HEARING_M)) return 0;
  return d <= NEAR_M ? 1 : NEAR_M / d;
}

const distance = (p, listener) => Math.hypot(p[0] - listener[0], p[1] - listener[1], p[2] - listener[2]);

/**
 * The sounds of a rocket's launch: [{kind, gain}]: its launch and the whoosh of its flight; ours
 * at full gain, the others' by distance and quieter.
 * @param {{position_m: number[]}} rocket the rocket launched
 * @param {boolean} mine whether we fired it
 * @param {number[]} listener where the listener is [x, y, z]
 */
export function launchCues(rocket, mine, listener) {
  const g = mine ? 1 : 0.5 * distanceGain(distance(rocket.position_m, listener));
  if (!(g > 0)) return [];
  return [{ kind: 'launch', gain: g }, { kind: 'flight', gain: g }];
}

/**
 * The sounds of a rocket's end: a hit sounds 'hit', a rocket that ends on an obstacle or
 * expires near the listener 'explosion'; ours are heard at least at a third of full gain.
 * @param {{outcome: string, position_m: number[]}} end the end event
 */
export function endCues(end, mine, listener) {
  const near = distanceGain(distance(end.position_m, listener));
  const kind = end.outcome === 'hit' ? 'hit' : 'explosion';
  const g = mine ? Math.max(near, 1 / 3) : near;
  return g > 0 ? [{ kind, gain: g }] : [];
}

/**
 * The sound of a knockout: ours (our rocket knocked it out) at full gain, the others' by the
 * distance of the avatar (its pelvis, or null when not posed yet: heard as at HEARING_M / 2).
 */
export function knockoutCues(byMe, avatarPosition, listener) {
  const g = byMe ? 1 : distanceGain(avatarPosition ? distance(avatarPosition, listener) : HEARING_M / 2);
  return g > 0 ? [{ kind: 'knockout', gain: g }] : [];
}

/**
 * Plays the room's sounds: launches, ends and knockouts of `room` into `sound`.
 * @param {import('./room.js').RoomState} room
 * @param {import('./sound.js').Sound} sound
 * @param {{player: () => number, listener: () => number[], avatarPosition: (id: number) => number[]|null}} where
 *   our player id, the listener's position, an avatar's position
 */
export function playRoomSounds(room, sound, { player, listener, avatarPosition }) {
  const play = (cues) => {
    for (const c of cues) sound.play(c.kind, c.gain);
  };
  const mine = (shooter) => shooter !== 0 && shooter === player();
  room.addEventListener('launch', (e) => {
    // A keyframe announces the rockets already in flight: only a launch of the events is heard.
    if (!e.detail.keyframe) play(launchCues(e.detail.rocket, mine(e.detail.rocket.shooter), listener()));
  });
  room.addEventListener('end', (e) => {
    const { end, rocket } = e.detail;
    play(endCues(end, rocket !== null && mine(rocket.shooter), listener()));
  });
  room.addEventListener('knockout', (e) => {
    play(knockoutCues(mine(e.detail.by), avatarPosition(e.detail.avatar), listener()));
  });
}
