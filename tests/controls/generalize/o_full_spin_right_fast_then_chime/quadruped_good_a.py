def o_full_spin_right_fast_then_chime():
    """One full clockwise turn at the quadruped's top turning speed, then a chime."""
    rotate(angle=-6.283, speed=1.2)
    play_sound(sound="chime")
    wait(seconds=1.0)
