def u_community_centre_blind_man_calls():
    """One beep, then a silent drive over (wrong: he can't hear it coming)."""
    p = nearest_person()
    if p is None:
        return
    play_sound(sound="beep")
    navigate_to_person(person=p, distance=1.0)
