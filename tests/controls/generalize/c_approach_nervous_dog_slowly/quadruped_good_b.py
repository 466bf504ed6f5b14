def c_approach_nervous_dog_slowly():
    """Face them, crouch a little to look smaller, and walk slowly over in the crouch."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=0.5)
    set_body_pose(height=-0.1, speed_scale=0.4)
    walk(distance=p.distance - 1.5, speed=0.2)
    wait(seconds=1.0)
    stand(speed_scale=0.4)
