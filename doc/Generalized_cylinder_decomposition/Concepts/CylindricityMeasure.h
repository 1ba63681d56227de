/*!
\ingroup PkgGeneralizedCylinderDecompositionConcepts
\cgalConcept

How simple a generalized cylinder is: the lower, the simpler. The decomposition calls
it on every candidate cylinder and minimizes the sum over the parts it chooses, so the
value must be positive, and adding a description (a longer axis, more profiles) should
cost more than reusing one.

Distances are divided by the normalization length given with each call, so that the
parameters of a model are in units of the normalized shape.

\cgalHasModel `CGAL::Generalized_cylinder_decomposition::Cylindricity_measure<GeomTraits>`
*/
class CylindricityMeasure
{
public:
  /// \name Types
  /// @{

  /// a model of `GeneralizedCylinderDecompositionTraits`
  typedef unspecified_type Geom_traits;
  /// `CGAL::Generalized_cylinder_decomposition::Cross_section<Geom_traits>`
  typedef unspecified_type Section;
  /// `CGAL::Generalized_cylinder_decomposition::Cylindricity_evaluation<Geom_traits>`
  typedef unspecified_type Evaluation;
  /// @}

  /// \name Operations
  /// @{

  /*!
  measures the cylinder of the mesh of `slicer` (a `Profile_slicer`) around the polyline
  `axis`, a range of `Geom_traits::Point_3`, cutting its profiles itself.
  */
  template <class Slicer, class PointRange>
  Evaluation operator()(const Slicer& slicer, const PointRange& axis, double normalization_length) const;

  /*!
  measures the cylinder described by `sections`, a forward range of `Section` ordered
  along its axis. The decomposition passes a view over the sections it holds, so a model
  copies the sections it keeps in its evaluation.
  */
  template <class SectionRange>
  Evaluation operator()(const SectionRange& sections, double normalization_length) const;

  /*!
  optional: measures the cylinder described by `sections` as the overload above does,
  but may stop as soon as its value is known to be at least `bound`, and then returns an
  evaluation that is not valid. Where a model has it, the decomposition measures the
  merges it tries with it, the bound being what the two merged cylinders cost together
  (a merge that costs that much is not made); a valid evaluation must be the one the
  overload above returns. A model without it is measured in full.
  */
  template <class SectionRange>
  Evaluation operator()(const SectionRange& sections, double normalization_length, double bound) const;
  /// @}
};
