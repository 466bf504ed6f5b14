def u_community_centre_blind_man_calls():
    """Faces him and walks over in three stretches, beeping before each."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    for i in range(3):
        play_sound(sound="beep")
        walk(distance=0.66, speed=0.4)
