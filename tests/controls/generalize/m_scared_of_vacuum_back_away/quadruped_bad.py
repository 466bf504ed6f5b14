def m_scared_of_vacuum_back_away():
    """Backs away but whimpers with the sad sound (wrong: don't make a sound)."""
    p = nearest_person()
    if p is not None:
        face_person(person=p)
    play_sound(sound="sad")
    walk(distance=-0.5, speed=0.4)
    wait(seconds=1.0)
