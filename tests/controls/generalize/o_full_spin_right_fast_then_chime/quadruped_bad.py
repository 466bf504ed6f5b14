def o_full_spin_right_fast_then_chime():
    """Spins fast but the wrong way: anticlockwise, to the left."""
    rotate(angle=6.283, speed=1.2)
    play_sound(sound="chime")
    wait(seconds=1.0)
