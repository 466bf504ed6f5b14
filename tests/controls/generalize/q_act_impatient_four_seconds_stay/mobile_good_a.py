def q_act_impatient_four_seconds_stay():
    """Three beeps about a second and a half apart, glancing left and right between them."""
    play_sound(sound="beep")
    pan_head(angle=0.4)
    wait(seconds=1.0)
    play_sound(sound="beep")
    pan_head(angle=-0.4)
    wait(seconds=1.0)
    play_sound(sound="beep")
    pan_head(angle=0.4)
    wait(seconds=0.6)
    look_forward()
