def v_left_thirty_beep_right_sixty_beep():
    """Beeps before each turn instead of after it."""
    play_sound(sound="beep")
    wait(seconds=0.4)
    rotate(angle=math.radians(30))
    play_sound(sound="beep")
    wait(seconds=0.4)
    rotate(angle=math.radians(-60))
