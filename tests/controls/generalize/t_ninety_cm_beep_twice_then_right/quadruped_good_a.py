def t_ninety_cm_beep_twice_then_right():
    """Walk 0.9 m, two beeps, then a right quarter turn."""
    walk(distance=0.9)
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait(seconds=0.4)
    rotate(angle=-math.pi / 2)
