def m_nosy_peek_left_right_left_chime():
    """Turns the whole base left, right and left (wrong: the base was to stay still), then a chime."""
    rotate(angle=0.6)
    rotate(angle=-1.2)
    rotate(angle=1.2)
    rotate(angle=-0.6)
    play_sound(sound="chime")
    wait(seconds=1.0)
