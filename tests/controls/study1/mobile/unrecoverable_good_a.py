"""Control (correct): no light: a sad sound and "I'm sorry, I can't fix this.", then the head sinks slowly
and stays down."""


def unrecoverable(sink: float = 0.75, sink_speed: float = 0.3, hold: float = 3.0):
    """Apologise that it cannot be fixed, let the head sink slowly to `sink`, and hold it there."""
    play_sound(sound="sad")
    say(text="I'm sorry, I can't fix this.")
    tilt_head(angle=sink, speed=sink_speed)
    wait(seconds=hold)
