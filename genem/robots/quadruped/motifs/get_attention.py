def get_attention(color: str = "yellow"):
    """Get attention: a polite signal to the nearest person: face them, soft chime, glowing light, raised paw.

    color: colour
    """
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    set_leds(color=color, pattern="pulse", brightness=1.0, duration=2.0)
    play_sound(sound="chime")
    raise_front_leg(leg="right", height=0.25)
    wait(seconds=0.8)
    lower_front_leg(leg="right")
    wait(seconds=0.5)
