def u_library_loud_caller():
    """Goes over and, once there, asks them gently to keep their voice down."""
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0)
    say(text="Hello! Could you keep your voice down a little, please? People are reading.")
