"""Control (correct): a red blink and a confused sound while the head sinks; then the red goes out and the
head comes back up (no green)."""


def recoverable(sink: float = 0.4, sink_speed: float = 0.6, regret: float = 1.5):
    """Blink red with a confused sound as the head sinks, hold, then the light goes off and the head comes up."""
    set_light(color="red", pattern="blink", brightness=0.9)
    play_sound(sound="confused")
    tilt_head(angle=sink, speed=sink_speed)
    wait(seconds=regret)
    lights_off()
    tilt_head(angle=0.0, speed=sink_speed)
    wait(seconds=0.5)
