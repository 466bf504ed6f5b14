def g_out_and_straight_back_single_beep(distance: float = 1.2):
    """Step forward and back with translate, a pause, then beep."""
    translate(forward=distance, speed=0.4)
    wait(seconds=0.5)
    translate(forward=-distance, speed=0.3)
    wait(seconds=0.3)
    play_sound(sound="beep")
