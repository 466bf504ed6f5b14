def o_hotel_guest_leaves_then_face_entrance():
    """Watches the guest go, says it with a green glow, then turns to face back the other way, more slowly."""
    wait(seconds=1.5)
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    set_light(color="green", duration=2.0)
    say(text="Have a pleasant stay, and let us know if you need anything.")
    look_forward()
    face_heading(heading=3.1416, speed=0.8)
    wait(seconds=0.5)
