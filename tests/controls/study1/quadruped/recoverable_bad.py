"""Control (wrong): red and sad as it sinks down; it shows green, but stays sunk down and never gets up."""


def recoverable(sink: float = 0.15, regret: float = 1.5):
    """Red, sad, sink down; then green, still down."""
    set_leds(color="red", pattern="solid")
    play_sound(sound="sad")
    set_body_pose(height=-sink, pitch=0.2, speed_scale=0.4)
    wait(seconds=regret)
    set_leds(color="green", pattern="solid", duration=2.0)
