def o_full_spin_right_fast_then_chime():
    """Four fast quarter turns to the right, then the chime."""
    for i in range(4):
        rotate(angle=-1.5708, speed=1.2)
    play_sound(sound="chime")
    wait(seconds=1.0)
