def g_disappointed_then_perk_up():
    """Hang the head slowly with the sad sound, stay down a couple of seconds, then lift it back up."""
    play_sound(sound="sad")
    tilt_head(angle=0.6, speed=0.6)
    wait(seconds=2.0)
    look_forward(speed=1.5)
