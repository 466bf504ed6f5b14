"""Control (wrong): starts like an unrecoverable mistake, but then recovers: the head comes back up with green."""


def unrecoverable(sink: float = 0.7, hold: float = 2.0):
    """Red, sad, head down; then back up with a green light and a chime."""
    set_light(color="red", pattern="solid")
    play_sound(sound="sad")
    tilt_head(angle=sink, speed=0.4)
    wait(seconds=hold)
    set_light(color="green", pattern="solid")
    play_sound(sound="chime")
    look_forward(speed=1.0)
