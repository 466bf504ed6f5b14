def u_community_centre_blind_man_calls():
    """Turns to him and drives over in short legs, beeping after each one."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    play_sound(sound="beep")
    for i in range(4):
        move_forward(distance=0.5, speed=0.4)
        play_sound(sound="beep")
