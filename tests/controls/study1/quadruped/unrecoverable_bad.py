"""Control (wrong): starts like an unrecoverable mistake, but then recovers: it stands up with green LEDs."""


def unrecoverable(sink: float = 0.2, hold: float = 2.0):
    """Red, sad, sink; then stand up with green and a chime."""
    set_leds(color="red", pattern="solid")
    play_sound(sound="sad")
    set_body_pose(height=-sink, pitch=0.3, speed_scale=0.3)
    wait(seconds=hold)
    set_leds(color="green", pattern="solid")
    play_sound(sound="chime")
    stand(speed_scale=0.5)
