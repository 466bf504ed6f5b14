def x_right_left_right_beep_at_each_side():
    """Pan right, beep, pan left, beep, pan right, beep, centre."""
    pan_head(angle=-0.8)
    play_sound(sound="beep")
    wait(seconds=0.3)
    pan_head(angle=0.8)
    play_sound(sound="beep")
    wait(seconds=0.3)
    pan_head(angle=-0.8)
    play_sound(sound="beep")
    wait(seconds=0.3)
    look_forward()
