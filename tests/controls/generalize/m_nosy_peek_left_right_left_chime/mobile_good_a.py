def m_nosy_peek_left_right_left_chime():
    """Head left, right, left, each a moment; back to the front; then a chime."""
    for angle in [0.6, -0.6, 0.6]:
        pan_head(angle=angle)
        wait(seconds=0.5)
    look_forward()
    play_sound(sound="chime")
    wait(seconds=1.0)
