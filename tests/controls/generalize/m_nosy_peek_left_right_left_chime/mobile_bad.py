def m_nosy_peek_left_right_left_chime():
    """Plays the chime first and then peeks around (wrong order: the chime comes once it's done looking)."""
    play_sound(sound="chime")
    for angle in [0.6, -0.6, 0.6]:
        pan_head(angle=angle)
        wait(seconds=0.5)
    look_forward()
