// The mute control: a button of the HUD (index.html's #mute) and the M key toggle the page's
// sound; the button shows the state (data-muted, aria-pressed) the Sound remembers.

/** The key that toggles the sound (KeyboardEvent.code). */
export const MUTE_KEY_CODE = 'KeyM';

/**
 * Binds the button and the M key (on `keys`, the window) to `sound`'s mute state.
 * @param {HTMLButtonElement} button
 * @param {import('./sound.js').Sound} sound
 * @param {EventTarget} keys where key presses are heard
 */
export function bindMuteButton(button, sound, keys) {
  const show = (muted) => {
    button.dataset.muted = String(muted);
    button.setAttribute('aria-pressed', String(muted));
    button.textContent = muted ? 'sound off (M)' : 'sound on (M)';
    button.title = muted ? 'unmute (M)' : 'mute (M)';
  };
  show(sound.muted);
  sound.onChange(show);
  button.addEventListener('click', () => {
    sound.unlock();
    sound.toggleMute();
    button.blur();  // keys go on moving the view, not pressing the button again
  });
  keys.addEventListener('keydown', (e) => {
    if (e.code !== MUTE_KEY_CODE || e.repeat || e.target instanceof HTMLInputElement) return;
    sound.toggleMute();
  });
}
