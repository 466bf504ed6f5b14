def k_chatty_full_spin_left_happy_beep():
    """A full left turn in two halves, a moment's pause, then a beep."""
    rotate(angle=math.pi, speed=1.2)
    rotate(angle=math.pi, speed=1.2)
    wait(seconds=0.3)
    play_sound(sound="beep")
    wait(seconds=0.5)
