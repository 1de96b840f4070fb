"""Wheel-rail contact kinds of the vehicle model: one module per kind, one small interface.

:class:`~vehicle_models.assembly.model.VehicleModel` asks :func:`contact_kind` for its wheels'
contact and then only calls, on the object it gets:

- ``connector(index)``: the Exudyn connector user function of wheelset ``index``'s contact
  with the rails (called while the model is built);
- ``generalised(nodes)`` (optional): the ``forceUserFunction`` of one ``ObjectGenericODE2``
  on all wheelsets' Tait-Bryan ``nodes`` that applies every contact, or None; the model then
  builds ``connector(index)`` per wheelset
  (:meth:`vehicle_models.machine_code.compiled_contact.CompiledContacts.generalised`);
- ``fed``: whether the PreStep calls ``update`` (the connectors have a per-step feed);
- ``update(positions, velocities, *, rows=None)``: the PreStep feed, with the wheelsets'
  centres and their velocities at the start of the step [m, m/s] (lists of 3 floats,
  wheelsets in order); returns their lateral offsets [m] or None;
- ``ahead``: whether ``update`` takes ``rows``, the wheelsets' track rows of this step
  (:meth:`vehicle_models.machine_code.track_ahead.TrackAhead.rows` of the points ``[*position,
  *velocity]`` from ``state.stations``), which the PreStep then computes in one call with
  the tangential elements' (else ``update`` computes them or needs none);
- ``wheelset_columns(name, out)``: the per-wheelset time series of the solved model (adds
  ``{name}.*`` columns to ``out``, :mod:`vehicle_models.run.recording`);
- ``rest_height``: the height [m] of a wheelset centre above the rail tops in the rigid,
  centred state (the rolling radius for a cone), for the initial poses.

Kinds: ``conical`` (:mod:`.conical`, the conical law of :mod:`contact.wheelset`) and
``profile`` (:mod:`.profile`, real wheel and rail profiles through a contact table,
:mod:`contact.profile_wheelset`). A further kind is a further module with these members and
a line in :func:`contact_kind`.
"""

from __future__ import annotations


def contact_kind(model, contact_table=None):
    """The contact kind of a model: ``profile`` when a contact table of real profiles is
    given, else ``conical``."""
    if contact_table is not None:
        from vehicle_models.contact_kinds.profile import ProfileContactKind

        return ProfileContactKind(model, contact_table)
    from vehicle_models.contact_kinds.conical import ConicalContactKind

    return ConicalContactKind(model)
