def y_fashion_show_front_follows_model():
    """Keeps turning its base to face the model as she walks past."""
    for i in range(100):
        p = nearest_person()
        if p is not None:
            face_person(person=p, speed=1.2)
        wait(seconds=0.05)
