def k_chatty_full_spin_left_happy_beep():
    """A slower full turn in four quarters, then a beep."""
    for i in range(4):
        rotate(angle=math.pi / 2, speed=0.8)
    play_sound(sound="beep")
    wait(seconds=0.5)
