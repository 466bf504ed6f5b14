def g_out_and_straight_back_single_beep(distance: float = 1.2):
    """Out slowly, a short pause, back up in two legs, settle, then beep."""
    move_forward(distance=distance, speed=0.3)
    wait(seconds=0.5)
    move_forward(distance=-distance / 2, speed=0.25)
    move_forward(distance=-distance / 2, speed=0.25)
    wait(seconds=0.3)
    play_sound(sound="beep")
