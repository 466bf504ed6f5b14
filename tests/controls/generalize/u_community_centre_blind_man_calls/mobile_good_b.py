def u_community_centre_blind_man_calls():
    """Talks to him as it goes: 'On my way', then 'Nearly there', and stops in front of him."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p)
    say(text="On my way!", wait=False)
    move_forward(distance=1.0, speed=0.4)
    say(text="Nearly there.", wait=False)
    navigate_to_person(person=p, distance=1.0, speed=0.4)
    say(text="I'm right in front of you.")
