def t_ninety_cm_beep_twice_then_right():
    """Beeps before setting off (wrong order: the beeps come after the drive)."""
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait(seconds=0.4)
    move_forward(distance=0.9)
    rotate(angle=-math.pi / 2)
