def r_two_left_spins_beep_each_dark():
    """Each spin in two half turns, a beep after every second half, in a loop, more slowly."""
    for spin in range(2):
        rotate(angle=3.1416, speed=0.8)
        rotate(angle=3.1416, speed=0.8)
        play_sound(sound="beep")
        wait(seconds=0.4)
