"""Control (correct): a confused sound, the antennas sag, the head sinks fully and stays."""


def unrecoverable(depth: float = 0.65, sink: float = 0.045, hold: float = 2.5):
    """Make a confused sound, let the antennas sag and the head sink into the body, and hold it."""
    play_sound(sound="confused")
    set_antennas(left=2.5, right=2.5, duration=1.0)
    set_head_pose(pitch=depth, z=-sink, duration=2.0)
    wait(seconds=hold)
