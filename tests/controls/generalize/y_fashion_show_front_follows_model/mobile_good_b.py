def y_fashion_show_front_follows_model():
    """Turns its base towards where the model is, over and over, looking at her too."""
    for i in range(60):
        p = nearest_person()
        if p is not None and p.distance < 4.5:
            face_point(x=p.x, y=p.y, speed=1.2)
            look_at_person(person=p, speed=2.0)
        wait(seconds=0.1)
