def t_ninety_cm_beep_twice_then_right():
    """Turns to the left instead of the right (wrong turning sense)."""
    walk(distance=0.9)
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait(seconds=0.4)
    rotate(angle=math.pi / 2)
