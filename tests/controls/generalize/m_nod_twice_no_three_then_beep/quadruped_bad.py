def m_nod_twice_no_three_then_beep():
    """Beeps first and then nods three times (wrong order: the beep comes after)."""
    play_sound(sound="beep")
    for i in range(3):
        set_body_pose(pitch=0.25)
        set_body_pose(pitch=0.0)
