"""Oracle animator: Wake up (Reachy Mini, asleep).

Reachy Mini starts in its sleeping pose (head sunk and bowed, antennas folded down; it has no light). It stirs
(an antenna twitches), then the antennas unfold as the head rises in stages over a few seconds, it stretches up
tall, looks around the room by turning its body and head, and greets the day with a chime.
"""


def stir(twitch: float = 0.4):
    """A sleepy twitch of the antennas, still folded."""
    set_antennas(left=3.0 - twitch, right=3.0, duration=0.3)
    set_antennas(left=3.0, right=3.0, duration=0.4)
    wait(seconds=0.4)


def unfold_and_rise(rise_time: float = 3.0, steps: int = 6, pitch: float = 0.6, sink: float = 0.04):
    """Unfold the antennas and raise the head from its bow (`pitch`, `sink` m down) in `steps` stages."""
    for i in range(steps):
        level = (i + 1) / steps
        set_antennas(left=3.0 * (1.0 - level), right=3.0 * (1.0 - level), duration=rise_time / steps)
        set_head_pose(pitch=pitch * (1.0 - level), z=-sink * (1.0 - level), duration=rise_time / steps)


def look_around(angle: float = 0.7, seconds: float = 1.2):
    """Turn body and head to look left, then right, then ahead."""
    turn_body(angle=angle, duration=seconds)
    pan_head(angle=0.3, duration=0.4)
    wait(seconds=0.3)
    turn_body(angle=-angle, duration=seconds * 1.6)
    pan_head(angle=-0.3, duration=0.5)
    wait(seconds=0.3)
    look_forward(duration=seconds)


def wake(rise_time: float = 3.0, stretch: float = 0.025, look_angle: float = 0.7, look_time: float = 1.2,
         asleep_for: float = 1.0):
    """Wake up from the sleeping pose: stir, unfold the antennas as the head rises over `rise_time` seconds,
    stretch up, look around the room and chime."""
    wait(seconds=asleep_for)
    stir(twitch=0.4)
    unfold_and_rise(rise_time=rise_time, steps=6, pitch=0.6, sink=0.04)
    set_head_pose(pitch=-0.2, z=stretch, duration=0.8)
    set_antennas(left=-0.2, right=-0.2, duration=0.3)
    wait(seconds=0.4)
    set_head_pose(duration=0.6)
    look_around(angle=look_angle, seconds=look_time)
    play_sound(sound="chime")
    set_antennas(duration=0.3)
