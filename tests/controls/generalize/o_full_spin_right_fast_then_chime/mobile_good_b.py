def o_full_spin_right_fast_then_chime():
    """Two fast half turns to the right, a short beat, then the chime."""
    rotate(angle=-3.1416, speed=1.5)
    rotate(angle=-3.1416, speed=1.5)
    wait(seconds=0.2)
    play_sound(sound="chime")
    wait(seconds=1.0)
