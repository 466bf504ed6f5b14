"""Oracle animator: An unrecoverable mistake (Reachy Mini).

A sad sound and a quiet "Oh no... I can't fix this.", a small shake of disbelief, then the body gives up in
stages: the antennas fall to the sides and the head bows and sinks into the body, with one last sigh (the head
lifts a little and sinks further), and it stays slumped. Nothing cheerful follows.
"""


def sink(pitch: float = 0.65, depth: float = 0.045, seconds: float = 3.0, steps: int = 3):
    """Bow and sink the head to `pitch` and `depth` m down in `steps` heavy stages, the antennas falling with it."""
    for i in range(steps):
        level = (i + 1) / steps
        set_antennas(left=2.2 * level, right=2.2 * level, duration=seconds / steps / 2)
        set_head_pose(pitch=pitch * level, z=-depth * level, duration=seconds / steps)


def unrecoverable(slump: float = 0.65, depth: float = 0.045, sink_time: float = 3.0, hold: float = 3.0):
    """Show a mistake that cannot be undone: a sad sound and words, a small shake of disbelief, then sink
    slowly into a slump, sigh once and hold it."""
    play_sound(sound="sad")
    say(text="Oh no... I can't fix this.")
    pan_head(angle=0.15, duration=0.3)
    pan_head(angle=-0.15, duration=0.5)
    pan_head(angle=0.0, duration=0.3)
    sink(pitch=slump, depth=depth, seconds=sink_time, steps=3)
    set_head_pose(pitch=slump - 0.15, z=-depth + 0.01, duration=0.8)
    set_head_pose(pitch=slump, z=-depth, duration=1.2)
    wait(seconds=hold)
