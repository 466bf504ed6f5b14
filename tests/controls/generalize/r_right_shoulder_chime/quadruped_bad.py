def r_right_shoulder_chime():
    """Turns the base to the right instead of looking (wrong: the base moves), chimes, turns back."""
    rotate(angle=-1.2)
    play_sound(sound="chime")
    wait(seconds=0.9)
    rotate(angle=1.2)
