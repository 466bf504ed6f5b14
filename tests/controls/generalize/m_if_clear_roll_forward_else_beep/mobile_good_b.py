def m_if_clear_roll_forward_else_beep():
    """Looks through everyone it can see; the way is clear, so it drives to the point a metre ahead, slowly."""
    blocked = False
    for p in get_people():
        if p.distance < 3.0 and abs(p.bearing) < 0.8:
            blocked = True
    if blocked:
        play_sound(sound="beep")
        wait(seconds=1.0)
    else:
        navigate_to(x=1.0, y=0.0, speed=0.3)
