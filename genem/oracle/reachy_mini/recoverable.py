"""Oracle animator: A recoverable mistake (Reachy Mini).

No light on this robot, so the mistake is shown by sound, words and posture: a wince (the antennas flinch back,
the head jerks down a little) with an "Oops!", a moment of looking away with the head lowered and the antennas
drooping, then it gathers itself: head up with a little lift, antennas perk, a happy sound and "There we go.",
back to where it started.
"""


def wince(flinch: float = 0.25):
    """A quick flinch: antennas thrown back, head jerks down by `flinch`."""
    set_antennas(left=0.9, right=0.9, duration=0.12)
    set_head_pose(pitch=flinch, z=-0.01, duration=0.15)


def recoverable(away: float = 0.6, lower: float = 0.45, hold: float = 1.2, lift: float = 0.12):
    """Wince and say "Oops!", look away with the head lowered and the antennas drooping for `hold` seconds, then
    lift the head, perk up, sound happy and come back to the start pose."""
    play_sound(sound="confused")
    wince(flinch=0.25)
    say(text="Oops!", wait=False)
    set_antennas(left=1.4, right=1.4, duration=0.6)
    set_head_pose(yaw=-away, pitch=lower, roll=0.15, z=-0.02, duration=0.8)
    wait(seconds=hold)
    set_head_pose(pitch=-lift, z=0.01, duration=0.6)
    set_antennas(left=-0.2, right=-0.2, duration=0.25)
    play_sound(sound="happy")
    say(text="There we go.")
    set_head_pose(duration=0.5)
    set_antennas(duration=0.3)
