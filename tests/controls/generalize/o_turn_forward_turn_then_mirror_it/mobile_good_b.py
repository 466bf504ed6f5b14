def o_turn_forward_turn_then_mirror_it():
    """The two legs as points: out on the left diagonal, face front, over on the right diagonal, face front."""
    navigate_to(x=0.433, y=0.25, speed=0.4)
    face_heading(heading=0.0)
    navigate_to(x=0.866, y=0.0, speed=0.4)
    face_heading(heading=0.0)
