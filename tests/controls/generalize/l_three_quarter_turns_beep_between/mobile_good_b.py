def l_three_quarter_turns_beep_between(turns: int = 3, speed: float = 0.7):
    """Turns to world headings of 90, 180 and 270 degrees, pausing for a beep between them."""
    face_heading(heading=math.radians(90), speed=speed)
    wait(seconds=0.3)
    play_sound(sound="beep")
    wait(seconds=0.6)
    face_heading(heading=math.radians(180), speed=speed)
    play_sound(sound="beep")
    wait(seconds=0.5)
    rotate(angle=math.radians(90), speed=speed)
