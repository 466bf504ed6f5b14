def v_left_thirty_beep_right_sixty_beep():
    """30 deg left, beep, 60 deg right, beep."""
    rotate(angle=math.radians(30))
    play_sound(sound="beep")
    wait(seconds=0.4)
    rotate(angle=math.radians(-60))
    play_sound(sound="beep")
    wait(seconds=0.4)
