def v_left_thirty_beep_right_sixty_beep():
    """Reads the second turn as 60 deg right of the start (ends at -60 deg)."""
    rotate(angle=math.radians(30))
    play_sound(sound="beep")
    wait(seconds=0.4)
    face_heading(heading=math.radians(-60))
    play_sound(sound="beep")
    wait(seconds=0.4)
