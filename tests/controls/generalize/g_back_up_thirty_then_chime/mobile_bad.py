def g_back_up_thirty_then_chime():
    """Backs up and chimes at once (wrong: the chime was for once they had gone past)."""
    move_forward(distance=-0.3, speed=0.3)
    play_sound(sound="chime")
    wait(seconds=5.0)
