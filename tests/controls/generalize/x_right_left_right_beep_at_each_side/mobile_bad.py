def x_right_left_right_beep_at_each_side():
    """Beeps back at the front after each glance."""
    pan_head(angle=-0.8)
    look_forward()
    play_sound(sound="beep")
    pan_head(angle=0.8)
    look_forward()
    play_sound(sound="beep")
    pan_head(angle=-0.8)
    look_forward()
    play_sound(sound="beep")
    wait(seconds=0.3)
