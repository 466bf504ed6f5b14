def b_praise_printer_fix(color: str = "green"):
    """Stand attentively facing the speaker; when they finish, glow and chime approvingly."""
    p = nearest_person()
    if p is None:
        return
    face_person(p, speed=0.6)
    wait(seconds=10.5)
    set_leds(color=color, pattern="wave", duration=2.5)
    play_sound(sound="chime")
    wait(seconds=1.0)
