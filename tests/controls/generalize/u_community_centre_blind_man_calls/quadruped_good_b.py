def u_community_centre_blind_man_calls():
    """Chimes now and then while it walks over, a second at a time."""
    p = nearest_person()
    if p is None:
        return
    for i in range(5):
        play_sound(sound="chime")
        navigate_to_person(person=p, distance=1.0, speed=0.5, timeout=1.0)
