def r_right_shoulder_chime():
    """Pans the head right over the shoulder, chimes, looks forward again."""
    pan_head(angle=-1.5)
    play_sound(sound="chime")
    wait(seconds=0.9)
    look_forward()
