def r_right_shoulder_chime():
    """Looks over the right shoulder and back, and only then chimes (wrong: not while looking)."""
    pan_head(angle=-1.5)
    look_forward()
    play_sound(sound="chime")
    wait(seconds=0.8)
