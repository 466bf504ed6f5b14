def n_right_120_two_steps_chime_each():
    """One 120 deg turn then two chimes (wrong: a chime after each of two steps)."""
    rotate(angle=math.radians(-120))
    play_sound(sound="chime")
    wait(seconds=0.9)
    play_sound(sound="chime")
    wait(seconds=0.9)
